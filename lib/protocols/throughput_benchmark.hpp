#pragma once
// The engine's throughput (README, "triax-bench"): only the stepping is
// timed, after the specimen is made. Mixtures: `mono` (equal coarse
// spheres) and `binary` (coarse and fine at size ratio 4, 20 % fines by
// mass). Workloads: a dense packing held at rest (the static cases), the
// dense creep of a frictionless servo compression (what triax-pack spends
// its steps on), and a drained shear (what triax-shear spends its steps on).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "dem/system.hpp"

namespace triax::protocols {

// A dense packing at `pressure`, frictionless as the study packs, then
// friction restored: the state the timed steps start from.
struct PackedCase {
  dem::ParticleSet particles;
  dem::Walls walls;
  std::uint64_t packing_steps = 0;
  bool converged = false;
};

using PackingProgress = std::function<void(std::uint64_t steps, double ubf, double stress)>;

// Builds and packs the named mixture with about `particles` spheres.
PackedCase pack_benchmark_case(const std::string& mixture, std::int64_t particles, double pressure,
                               const dem::Material& material, const dem::Numerics& numerics,
                               std::uint64_t seed, const PackingProgress& progress);

// The mixture placed at random and compressed frictionless by servo walls
// until their mean stress first reaches `pressure`: a dense packing still
// creeping, where a pack's steps go. converged is whether it got there.
PackedCase compress_benchmark_case(const std::string& mixture, std::int64_t particles, double pressure,
                                   const dem::Material& material, const dem::Numerics& numerics,
                                   std::uint64_t seed, const PackingProgress& progress);

struct ThroughputResult {
  std::uint64_t particles = 0;
  std::uint64_t steps = 0;
  double seconds = 0.0;       // wall clock
  double cpu_seconds = 0.0;   // this process's CPU time (all threads): robust to a busy machine
  double particle_steps_per_second = 0.0;
  std::uint64_t neighbour_rebuilds = 0;     // during the timed steps
  std::uint64_t renumberings = 0;           // during them (dem/system.hpp, "Renumbering")
  double contacts_per_particle = 0.0;       // 2 M_bb / N, ball-ball with positive overlap
  double candidates_per_particle = 0.0;     // neighbour-list pairs / N
  double timestep = 0.0;
  double unbalanced_ratio = 0.0;            // after the timed steps
  double mean_wall_stress = 0.0;            // Pa, the six walls' mean, after them
  // One neighbour-list build, seconds per particle: the size-aware grid, and
  // a single grid with cells sized for the largest particles.
  double rebuild_seconds_per_particle = 0.0;
  double coarse_grid_rebuild_seconds_per_particle = 0.0;
};

// Steps `system` `steps` times with walls servo-held at `pressure` and times
// it (the static cases; frictionless, the pack's creep).
ThroughputResult time_stepping(dem::System& system, std::uint64_t steps, double pressure);

// Times `steps` steps of a drained shear of `start` (ShearProtocol: axial
// walls at `strain_rate`, lateral walls servo-held at `pressure`, with its
// records and states), and returns the sheared system's final state.
ThroughputResult time_shear(const dem::SystemState& start, std::uint64_t steps, double pressure,
                            double strain_rate, dem::SystemState& end);

// The same work as `copies` independent one-thread runs at once: each of
// `copies` threads of this process steps its own copy of `start`, made by
// that thread, `steps` times (held at rest by servo walls at `pressure`
// as time_stepping does, or, given a strain rate, sheared as time_shear
// does); their summed particle-steps/s. A run on that many threads over
// this is its efficiency with what the machine limits (shared caches and
// memory, a VM's slow phases) taken out: the ceiling of that many cores
// for this work, here and now.
double independent_copies_rate(const dem::SystemState& start, std::uint64_t steps, double pressure,
                               std::optional<double> shear_strain_rate, int copies);

}  // namespace triax::protocols
