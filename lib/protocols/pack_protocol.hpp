#pragma once
// Protocol step 1 (PHYSICS.md, Protocol): pack a specimen. The spheres (placed
// at random without overlap in an enlarged cell, or imported) are compressed
// by all six walls, servo-controlled to one isotropic pressure, at the
// packing friction (0 in the study: the densest state), until equilibrium:
// the unbalanced force ratio below its limit and every wall within
// tolerance of the target. Failing to get there within max_steps is a
// result the caller must treat as a failure (converged() is false).
//
// Config keys (read by lib/stage/pack_stage.cpp; units converted there):
//   specimen.fines_content          0       1      [0, 1)   mass (= solid volume) fraction of fines
//   specimen.coarse_diameter_mm     0.216   mm     (0, inf)
//   specimen.size_ratio             4       1      [1, 20]  coarse / fine diameter
//   specimen.coarse_count           200     1      [1, 1e8] coarse particles (all of them at f = 0);
//                                                           the study's Table 3: 14169 at f = 0
//   specimen.seed                   1       1      [0, 2^53] placement seed
//   specimen.placement_solid_fraction 0.25  1      (0, 0.35] solid fraction of the enlarged cell
//   specimen.import_csv             none    path            spheres x,y,z,r[,fraction] (m) instead
//                                                           of random placement; the walls start at
//                                                           their bounding box. Excludes the keys
//                                                           above (giving both is an error).
//   specimen.import_max_overlap     0.01    1      [0, 0.5] largest overlap of two imported spheres,
//                                                           as a fraction of the smaller radius
//                                                           (more is refused: exit 2)
//   pack.pressure_kpa               10      kPa    (0, inf) isotropic packing pressure
//   pack.friction                   0       1      [0, inf) inter-particle friction while packing
//   pack.unbalanced_ratio_limit     1e-4    1      (0, 1)   equilibrium: unbalanced force ratio below
//   pack.stress_tolerance           0.005   1      (0, 1)   equilibrium: every wall within this
//                                                           relative error of the target
//   pack.servo_gain                 0.5     1      (0, 1]   servo beta in G = beta A_w / (k_walls dt)
//   pack.precompression_factor      10      1      [1, 1000] first to this times the pressure, then back
//                                                           (1: straight to the pressure)
//   pack.max_steps                  50000000 1     [1, 1e12] both stages; non-convergence within it: exit 1
//   pack.settle_window_steps        0       1      [0, 1e9] the settled-void-ratio rule (0: off; a
//                                                           multiple of 200): a stage also ends when e
//                                                           stayed within the change below over this
//                                                           many steps, the walls within tolerance and
//                                                           the ratio below 10x its limit
//   pack.settle_void_ratio_change   1e-4    1      (0, 0.1) the largest change of e over that window
// (the other numbers, the check interval of 200 steps and the wall speed
// cap of 1e-3 r_min per step, are CompressionSettings' defaults).
//
// Measured (frictionless, 10 kPa, seed 1, one thread; README "A pack that
// converges fast"): straight to the pressure, 1000 equal spheres took
// ~0.71M steps to e = 0.7023, and 200 coarse + 3200 fine (f = 0.2) were
// still creeping after 0.55M (e 0.513 at 0.3M, 0.491 at 0.55M): a
// frictionless packing at p / k0 = 2.5e-5 keeps rearranging, each event at
// the pace of d sqrt(rho / p) ~ 1000 steps, so the state at which the
// unbalanced ratio first dips below its limit is a point on a slow creep.
// With the precompression at 10x: 156k steps, e = 0.7017 (equal spheres),
// and 260k steps, e = 0.4650 (binary: far nearer the densest state). At
// 100x the overlaps (1e-2 d) densify the equal spheres by 0.012: too far.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "protocols/isotropic_compression.hpp"
#include "protocols/resumable.hpp"

namespace triax::protocols {

struct PackSettings {
  double pressure = 10e3;                // Pa
  // The compression first goes to equilibrium at precompression_factor x
  // pressure (the same unbalanced ratio limit, walls within 1 %), then the
  // walls servo back to the pressure itself (1 = one stage).
  // Why (measured, README "A pack that converges fast"): a frictionless
  // packing at p / k0 = 2.5e-5 creeps towards its densest state at the pace
  // of the pressure's inertial time d sqrt(rho / p), ~1000 steps per
  // rearrangement at 10 kPa; at 10x the pressure that time is sqrt(10)
  // shorter, and unloading a frictionless packing is elastic.
  double precompression_factor = 10.0;
  double friction = 0.0;                 // inter-particle, while packing
  double unbalanced_ratio_limit = 1e-4;  // PHYSICS.md equilibrium
  double stress_tolerance = 0.005;       // relative, per wall
  double servo_gain = 0.5;               // beta
  std::uint64_t max_steps = 50000000;
  std::uint64_t check_interval = 200;    // steps between equilibrium checks
  // The settled-void-ratio rule of both stages (CompressionSettings; 0 = off).
  std::uint64_t settle_window = 0;
  double settle_void_ratio_change = 1e-4;
};

// The settings as the compression of each stage sees them: the final one
// at the pressure, and the precompression before it (when factor > 1).
CompressionSettings compression_settings(const PackSettings& settings);
CompressionSettings precompression_settings(const PackSettings& settings);

// What a packed specimen is, measured on the System (all SI).
struct PackSummary {
  double void_ratio = 0.0;            // e = (V - V_s) / V_s
  double fines_content = 0.0;         // V_fines / V_s from the particles themselves (exact to the particle)
  std::int64_t coarse_count = 0;
  std::int64_t fine_count = 0;
  double cell_size_over_d_max = 0.0;  // cube root of the box volume / largest diameter
  double unbalanced_ratio = 0.0;
  double mean_wall_stress = 0.0;      // Pa, mean of the six walls
  double worst_wall_error = 0.0;      // max over walls of |s_w / target - 1|
  double mean_coordination = 0.0;     // walls included
  std::uint64_t steps = 0;            // steps of the compression, both stages
  std::uint64_t precompression_steps = 0;  // of which at the precompression pressure
  StopRule stopped_by = StopRule::none;    // of the final stage
};

// Walls at the bounding box of the spheres (each touches without overlap).
dem::Walls bounding_box_walls(const dem::ParticleSet& particles);

// Pairs of spheres overlapping by more than `tolerance` times the smaller
// radius (r_i + r_j - |x_j - x_i| > tolerance min(r_i, r_j)): how many, and
// the one with the largest relative overlap.
struct SphereOverlaps {
  std::int64_t count = 0;
  dem::Pair worst{-1, -1};
  double worst_relative = 0.0;  // its overlap / min(r_i, r_j)
};
SphereOverlaps find_overlaps(const dem::ParticleSet& particles, double tolerance);

// Largest overlap in the System, as a fraction of the fine (smallest)
// radius: ball-ball (r_i + r_j - |x_j - x_i|) and ball-wall.
double max_overlap_over_min_radius(const dem::System& system);

class PackProtocol final : public ResumableProtocol {
 public:
  // Fresh: `initial` is the placed or imported specimen; its friction is
  // replaced by settings.friction and its six walls are put under servo
  // control at settings.pressure.
  PackProtocol(const dem::SystemState& initial, const PackSettings& settings);
  // Resume: a checkpoint written by checkpoint() of a run with the same
  // settings (std::invalid_argument if it is not a pack checkpoint).
  PackProtocol(const ProtocolCheckpoint& checkpoint, const PackSettings& settings);

  bool advance(std::uint64_t steps) override;
  // Finished at the pressure, or out of steps in either stage.
  bool done() const override { return compression_.finished(); }
  double fraction_done() const override;
  std::string progress_text() const override;
  std::uint64_t steps_taken() const override { return compression_.steps(); }
  std::uint64_t particle_count() const override { return system_->particles().size(); }
  ProtocolCheckpoint checkpoint() const override;

  // Only meaningful once done(): equilibrium reached within max_steps.
  bool converged() const { return !precompressing() && compression_.converged(); }
  // Still in the first stage, at precompression_factor x pressure.
  bool precompressing() const { return stage_ == 0; }
  const dem::System& system() const { return *system_; }
  const PackSettings& settings() const { return settings_; }
  PackSummary summary() const;
  // Every equilibrium check of both stages: step, stage (0 precompression,
  // 1 at the pressure), unbalanced ratio, void ratio, mean wall stress and
  // worst wall error.
  Table convergence() const;

 private:
  void finish_precompression();

  PackSettings settings_;
  std::unique_ptr<dem::System> system_;
  int stage_ = 0;  // 0: precompression, 1: at the pressure
  std::uint64_t precompression_steps_ = 0;
  std::vector<CompressionProgress> precompression_history_;  // once the first stage is over
  IsotropicCompression compression_;  // of the current stage
};

}  // namespace triax::protocols
