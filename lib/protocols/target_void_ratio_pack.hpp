#pragma once
// A pack that reaches a given void ratio at the packing pressure
// (pack.target_void_ratio; the study's Fig. 16 specimens: e0 = 0.50). The
// usual DEM practice: the packing friction decides how loose a servo
// compression jams (0: the densest state; more: looser), so a bracketed
// search over that friction, each trial a whole pack of the same placed
// specimen, ends at the friction whose pack lands within the tolerance.
//
// Trials: friction 0 and max_friction first (the reachable range, measured:
// a target outside it is unreachable), then regula falsi with the Illinois
// halving on e(mu) within the bracket. e(mu) of one specimen is a
// deterministic function, increasing up to its noise; a trial that lands
// outside the bracket's values narrows nothing and counts as a trial.
//
// Config keys (lib/stage/pack_stage.cpp):
//   pack.target_void_ratio            none  1  (0, 10)    the e0 to reach at pack.pressure_kpa
//   pack.target_void_ratio_tolerance  0.005 1  (0, 0.1)   |e0 - target| within it
//   pack.target_max_friction          1     1  (0, 10]    the loosest end of the search
//   pack.target_max_trials            16    1  [2, 100]   packs before giving up (exit 1)
// pack.friction must not be given with a target (the search sets it).
#include <cstdint>
#include <memory>
#include <vector>

#include "protocols/pack_protocol.hpp"

namespace triax::protocols {

struct TargetVoidRatio {
  double void_ratio = 0.5;
  double tolerance = 0.005;
  double max_friction = 1.0;
  int max_trials = 16;
};

struct PackTrial {
  double friction = 0.0;
  double void_ratio = 0.0;
  std::uint64_t steps = 0;
  bool converged = false;
};

class TargetVoidRatioPack final : public ResumableProtocol {
 public:
  // `initial`: the placed or imported specimen every trial starts from
  // (also on resume: the checkpoint holds only the current trial).
  TargetVoidRatioPack(const dem::SystemState& initial, const PackSettings& settings, const TargetVoidRatio& target);
  TargetVoidRatioPack(const dem::SystemState& initial, const ProtocolCheckpoint& checkpoint,
                      const PackSettings& settings, const TargetVoidRatio& target);

  bool advance(std::uint64_t steps) override;
  bool done() const override { return finished_; }
  double fraction_done() const override;
  std::string progress_text() const override;
  std::uint64_t steps_taken() const override;  // over all trials
  std::uint64_t particle_count() const override { return trial_->particle_count(); }
  ProtocolCheckpoint checkpoint() const override;

  // Once done(): found (a trial within tolerance), or why not.
  bool found() const;
  // The target lies outside [e(0), e(max_friction)] (both trials converged).
  bool unreachable() const;
  // A trial did not reach equilibrium within pack.max_steps.
  bool trial_failed() const { return !trials_.empty() && !trials_.back().converged; }
  const std::vector<PackTrial>& trials() const { return trials_; }
  const TargetVoidRatio& target() const { return target_; }
  // The last trial: the found one when found().
  const PackProtocol& last_trial() const { return *trial_; }

 private:
  void start_trial(double friction);
  void finish_trial();
  double next_friction() const;

  dem::SystemState initial_;
  PackSettings settings_;
  TargetVoidRatio target_;
  std::unique_ptr<PackProtocol> trial_;
  std::vector<PackTrial> trials_;  // finished trials, in order
  // The bracket: frictions whose packs lie below and above the target.
  double low_friction_ = 0, low_void_ratio_ = 0, high_friction_ = 0, high_void_ratio_ = 0;
  int low_halvings_ = 0, high_halvings_ = 0;  // Illinois: a side kept twice is halved
  bool finished_ = false;
};

}  // namespace triax::protocols
