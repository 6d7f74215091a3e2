#pragma once
// A binary specimen's recipe (PHYSICS.md, Specimen) and the random,
// overlap-free placement of its spheres in an enlarged cubic cell.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "dem/material.hpp"
#include "dem/particles.hpp"
#include "dem/walls.hpp"

namespace triax::protocols {

struct SpecimenSpec {
  double fines_content = 0.0;        // mass (= solid volume) fraction of fines, [0, 1)
  double coarse_diameter = 0.216e-3; // m, the coarse fraction's mean
  double size_ratio = 4.0;           // coarse / fine mean diameter, >= 1
  std::int64_t coarse_count = 200;   // coarse particles (all particles when f = 0)
  // The exact number of fines (Table 3 gives them). Absent: the count whose
  // volume is nearest fines_content. Given with fines_content_given, the
  // two must agree within one fine particle's mass.
  std::optional<std::int64_t> fine_count;
  bool fines_content_given = true;
  // Each fraction's diameters uniform in mean (1 +- size_spread), [0, 0.5);
  // 0: one size per fraction.
  double size_spread = 0.0;
  // Instead of coarse_count: the packed cell edge over the largest
  // diameter; the counts follow from an estimate of the packed void ratio
  // (estimated_packed_void_ratio).
  std::optional<double> cell_over_d_max;
  std::uint64_t seed = 1;
  // Solid fraction of the enlarged cell the spheres are scattered in.
  double placement_solid_fraction = 0.25;
};

struct ParticleCounts {
  std::int64_t coarse = 0;
  std::int64_t fine = 0;
  // What the integer counts give: exact to the particle.
  double fines_content = 0.0;
};

// Throws InputError naming the key (specimen.*) and the allowed range.
void validate(const SpecimenSpec& spec);

// The counts: fine_count when given, else N_f = round(f / (1 - f) N_c R^3),
// the count whose volume fraction is nearest the target (with a size spread
// the drawn diameters decide, in place_random). N_c from cell_over_d_max
// when that is given. fines_content is what the counts give (mean sizes).
ParticleCounts particle_counts(const SpecimenSpec& spec);

// The void ratio a frictionless pack at 10 kPa is expected to reach, used
// only to size a cell by cell_over_d_max (a 5 % error in the cell edge is a
// 15 % error in 1 + e): Table 3's e0 less a wall layer 1 / (L / d_max),
// plus the layer of the requested cell (specimen.cpp).
double estimated_packed_void_ratio(double fines_content, double cell_over_d_max);

struct PlacedSpecimen {
  dem::ParticleSet particles;  // coarse first, then fines; at rest
  dem::Walls walls;            // the enlarged cell's planes
  ParticleCounts counts;
};

// Called every kPlacementReport spheres placed (and once at the end) with
// the count placed and the total: a placement of millions of spheres takes
// minutes, so it shows progress, and may throw to stop it.
using PlacementProgress = std::function<void(std::int64_t placed, std::int64_t total)>;
inline constexpr std::int64_t kPlacementReport = 1 << 16;

// Random sequential placement without overlap (deterministic in the seed),
// numbered in space order (dem/space_order.hpp), along `order`.
PlacedSpecimen place_random(const SpecimenSpec& spec, const PlacementProgress& progress = {},
                            dem::ParticleOrder order = dem::ParticleOrder::z_curve);

// An upper estimate of a pack's memory for `particles` spheres, bytes:
// measured 1.1 KiB per particle (16,474, f_c 5 %) and 1.8 KiB (14,169 equal
// spheres: more neighbours each) at the peak, checkpoint copy included;
// taken as 2 KiB plus 64 MiB for the program.
double pack_memory_estimate(std::int64_t particles);

}  // namespace triax::protocols
