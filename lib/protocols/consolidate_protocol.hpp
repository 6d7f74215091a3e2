#pragma once
// Consolidation (PHYSICS.md, Protocol 2): restore the inter-particle
// friction of a packed specimen and raise the isotropic stress step by step
// through the confining pressures, reaching equilibrium at each (one
// IsotropicCompression per target), and keep the equilibrated state and a
// row of measurements at every target. Each kept state starts a shear test.
//
// Config keys (read by lib/stage/consolidate_stage.cpp; SI inside):
//   consolidate.pressures_kpa           list, kPa; each in (0, inf), strictly
//                                       increasing, at least one, none below
//                                       the input state's own pressure, each
//                                       a distinct whole number of Pa after
//                                       rounding (the state names);
//                                       default the study's
//                                       [10, 20, 50, 100, 200, 300, 400, 600, 800, 1000]
//   consolidate.unbalanced_ratio_limit  1e-4, (0, 1): equilibrium when the
//                                       unbalanced force ratio is below it ...
//   consolidate.stress_tolerance        0.005, (0, 1): ... and every wall's
//                                       stress within this relative error
//   consolidate.servo_gain              0.5, (0, 1]: servo beta of the walls
//   consolidate.max_steps_per_pressure  5000000, [1, 1e12]: steps allowed to
//                                       reach one target; more is a failure
//                                       (exit 1) naming the pressure
//   material.friction                   0.5, [0, inf): the friction restored
//                                       (io::read_material, with the rest of
//                                       material.* and numerics.*)
//
// Equilibrium is checked every CompressionSettings::check_interval (200)
// steps counted from the start of each target, so every decision depends on
// step counts alone and a resumed run repeats the very same steps.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "protocols/isotropic_compression.hpp"
#include "protocols/resumable.hpp"

namespace triax::protocols {

// The study's confining pressures (PHYSICS.md, Protocol), Pa.
std::vector<double> study_confining_pressures();

struct ConsolidationSettings {
  std::vector<double> pressures = study_confining_pressures();  // Pa, targets in order
  double friction = 0.5;                       // restored inter-particle friction
  double unbalanced_limit = 1e-4;              // equilibrium: unbalanced force ratio below this
  double stress_tolerance = 0.005;             // and every wall within this relative error
  double gain_factor = 0.5;                    // servo beta
  std::uint64_t max_steps_per_pressure = 5000000;
  std::uint64_t check_interval = 200;          // steps between equilibrium checks
  double max_wall_travel_per_step = 1e-3;      // servo speed cap, fraction of r_min per step
};

// SettingsError naming the field and the allowed range (the stage names
// the key it was read from).
void validate(const ConsolidationSettings& settings);

// The name of the state kept at `pressure` (Pa): the pressure rounded to a
// whole number of Pa, "100000" for 100 kPa.
std::string consolidated_state_name(double pressure);

// The columns of the consolidation table, in order, and their units.
// pressure (Pa, the target), void_ratio, skeleton_void_ratio,
// coordination_number (mean over all particles, walls included),
// rattler_fraction_fines, mechanical_coordination_number (non-rattlers
// only), unbalanced_ratio, steps (taken at this target), mean_wall_stress
// (Pa, the mean of the six walls).
const std::vector<std::string>& consolidation_columns();
const std::vector<std::string>& consolidation_units();

class ConsolidationProtocol : public ResumableProtocol {
 public:
  // Fresh: from a state (e.g. a pack's), whose material and numerics are
  // used as they are except the friction, which becomes settings.friction.
  ConsolidationProtocol(const dem::SystemState& start, const ConsolidationSettings& settings);
  // Resume: InputError if the checkpoint is not a consolidation's or does
  // not fit `settings` (another number of pressures, a different target).
  ConsolidationProtocol(const ProtocolCheckpoint& checkpoint, const ConsolidationSettings& settings);

  // Non-convergence within max_steps_per_pressure throws std::runtime_error
  // naming the pressure.
  bool advance(std::uint64_t steps) override;
  bool done() const override { return index_ >= settings_.pressures.size(); }
  double fraction_done() const override;
  std::string progress_text() const override;
  // All steps of this consolidation (the input state's own steps excluded).
  std::uint64_t steps_taken() const override;
  std::uint64_t particle_count() const override { return system_->particles().size(); }
  // Scalars: pressure_index (targets reached), compression_steps (the
  // current IsotropicCompression's step counter), pressure_count and
  // target_stress (Pa; to check a resume against its settings). Tables:
  // "consolidation". States: one per target reached, by
  // consolidated_state_name.
  ProtocolCheckpoint checkpoint() const override;

  const ConsolidationSettings& settings() const { return settings_; }
  const dem::System& system() const { return *system_; }
  // One row per target reached, consolidation_columns() in order.
  const Table& table() const { return table_; }
  // The equilibrated state at each target reached, by consolidated_state_name.
  const std::map<std::string, dem::SystemState>& states() const { return states_; }

 private:
  // The current target's compression.
  CompressionSettings compression_settings() const;
  void start_compression();
  void record_equilibrium();

  ConsolidationSettings settings_;
  std::unique_ptr<dem::System> system_;
  std::optional<IsotropicCompression> compression_;  // the current target's (none when done)
  std::size_t index_ = 0;                            // targets reached
  Table table_;
  std::map<std::string, dem::SystemState> states_;
};

}  // namespace triax::protocols
