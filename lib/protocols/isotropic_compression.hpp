#pragma once
// Servo all six walls to one isotropic stress and step until equilibrium
// (PHYSICS.md, Protocol 1-2): the unbalanced force ratio below its limit
// and every wall within tolerance of the target.
#include <cstdint>
#include <functional>
#include <vector>

#include "dem/system.hpp"

namespace triax::protocols {

struct CompressionSettings {
  double target_stress = 10e3;       // Pa
  double stress_tolerance = 0.005;   // relative, per wall
  double unbalanced_limit = 1e-4;    // PHYSICS.md equilibrium
  double gain_factor = 0.5;          // servo beta
  // Wall speed cap as a fraction of the smallest radius per time step:
  // fast enough to close an enlarged cell in ~10^4 steps, slow enough that
  // a wall never overlaps a particle by more than ~1e-3 r in one step.
  double max_wall_travel_per_step = 1e-3;
  std::uint64_t max_steps = 5000000;
  std::uint64_t check_interval = 200;  // steps between equilibrium checks
  // The settled-void-ratio rule (0 = off): equilibrium also when, over the
  // last settle_window steps, the void ratio stayed within
  // settle_void_ratio_change, the walls within tolerance and the
  // unbalanced ratio below kSettledRatioFactor x its limit. Why: large
  // frictionless packings at low pressure hold e to 1e-5 for millions of
  // steps while the ratio wanders at 2e-4 - 1e-3 (README, "A pack that
  // converges fast"). A whole number of check intervals.
  std::uint64_t settle_window = 0;
  double settle_void_ratio_change = 1e-4;
};

// The settled rule still asks for a small ratio: 10x the limit.
inline constexpr double kSettledRatioFactor = 10.0;

// Which rule ended a compression.
enum class StopRule { none, unbalanced_ratio, settled_void_ratio };
const char* stop_rule_name(StopRule rule);

struct CompressionProgress {
  std::uint64_t steps = 0;
  double unbalanced_ratio = 0.0;
  double worst_wall_error = 0.0;  // max over walls of |s_w / target - 1|
  double mean_stress = 0.0;       // Pa, mean of the six walls
  double void_ratio = 0.0;
};

struct CompressionResult {
  bool converged = false;
  CompressionProgress last;
};

// The compression as a resumable computation: advance() steps in chunks of
// check_interval and stops at equilibrium or after max_steps. Its only
// state besides the System is the step counter (the servo settings live
// in the walls), so a checkpoint needs steps() alone.
class IsotropicCompression {
 public:
  // Servo-controls all six walls of `system` at the target (not on resume),
  // counting steps from `steps_taken` (a compression that follows another).
  IsotropicCompression(dem::System& system, const CompressionSettings& settings, std::uint64_t steps_taken = 0);
  // Continue one that had taken `steps_taken` steps (a checkpoint), with
  // the checks it had recorded (history()).
  IsotropicCompression(const CompressionSettings& settings, std::uint64_t steps_taken,
                       std::vector<CompressionProgress> history = {});

  // Steps at most `steps` more (rounded up to whole check intervals);
  // true when finished (converged or out of steps).
  bool advance(dem::System& system, std::uint64_t steps);
  bool finished() const { return converged_ || steps_ >= settings_.max_steps; }
  bool converged() const { return converged_; }
  StopRule stopped_by() const { return stopped_by_; }
  // Every check of this compression, in order (the settled rule's window
  // and the artifact's convergence trace).
  const std::vector<CompressionProgress>& history() const { return history_; }
  std::uint64_t steps() const { return steps_; }
  const CompressionProgress& last() const { return last_; }
  const CompressionSettings& settings() const { return settings_; }

 private:
  CompressionSettings settings_;
  std::uint64_t steps_ = 0;
  bool converged_ = false;
  StopRule stopped_by_ = StopRule::none;
  CompressionProgress last_;
  std::vector<CompressionProgress> history_;

  bool settled() const;
};

// Measure how far `system` is from isotropic equilibrium at `target`.
CompressionProgress equilibrium_progress(const dem::System& system, double target_stress);

// The whole compression in one call, `progress` at every check (may be
// empty). Leaves the walls servo-controlled at the target.
CompressionResult compress_isotropically(dem::System& system, const CompressionSettings& settings,
                                         const std::function<void(const CompressionProgress&)>& progress = {});

}  // namespace triax::protocols
