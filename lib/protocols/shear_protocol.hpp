#pragma once
// Drained triaxial compression (PHYSICS.md, Protocol 3): the top and bottom
// walls (z+, z-) approach each other at a constant speed giving the axial
// strain rate, v = rate H0 / 2 per wall (H0 the height at the shear start),
// while the four lateral walls stay servo-controlled at the confining
// pressure; stop at the final axial strain. Every event (record rows,
// recorded states, the end) falls on a step count fixed at the start, so a
// resumed shear makes the very same rows and states as an uninterrupted one.
//
// The config keys are the stage's (lib/stage/shear_stage.cpp reads them;
// the README's "Stage keys" documents them); ShearSettings below holds their
// values in SI. The /history columns, their units and meanings are listed
// once, in kColumns (shear_protocol.cpp).
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "protocols/resumable.hpp"

namespace triax::protocols {

struct ShearSettings {
  double confining_pressure = 100e3;    // Pa, the lateral walls' target
  double strain_rate = 1.0;             // 1/s
  // > 0: the rate instead comes from this inertial number at the confining
  // pressure, strain_rate = I sqrt(p_c / rho) / d (Eq. 4's d and rho, as the
  // /history column inertial_number), so that a convergence study can hold I
  // fixed across pressures and specimens. 0: strain_rate as given.
  double inertial_number = 0.0;
  double final_axial_strain = 0.20;
  double record_interval_strain = 0.20 / 500;
  std::vector<double> state_strains = {0.01, 0.05, 0.1, 0.2};  // increasing, each in (0, final]
  double servo_gain = 0.5;
  double servo_max_wall_travel = 1e-3;  // lateral walls' speed cap, r_min per step
};

// SettingsError naming the field when out of range (the stage names the
// key it was read from).
void validate(const ShearSettings& settings);

// The study's Table 4: the strain rate (1/s) from each confining pressure
// (kPa) up.
inline const std::vector<double> kTable4PressuresKpa = {10, 20, 50, 100};
inline const std::vector<double> kTable4StrainRates = {0.08, 0.25, 0.5, 1.0};

// The rate of the schedule's last pressure at or below p_kpa (the first
// one's below the schedule). The lists are as long, at least 1, pressures
// increasing (the stage checks them).
double scheduled_strain_rate(const std::vector<double>& pressures_kpa, const std::vector<double>& rates, double p_kpa);

// "axial_strain_0.05": the /states name of a state recorded at a strain.
std::string state_name_for_strain(double strain);

class ShearProtocol final : public ResumableProtocol {
 public:
  // A fresh shear of `start`, stepped with start.material and
  // start.numerics. Records the row at step 0.
  ShearProtocol(const dem::SystemState& start, const ShearSettings& settings);
  // Continue from a checkpoint() made with the same settings.
  ShearProtocol(const ProtocolCheckpoint& checkpoint, const ShearSettings& settings);

  bool advance(std::uint64_t steps) override;
  bool done() const override { return steps_ >= total_steps_; }
  double fraction_done() const override;
  std::string progress_text() const override;
  std::uint64_t steps_taken() const override { return steps_; }
  std::uint64_t particle_count() const override { return system_->particles().size(); }
  ProtocolCheckpoint checkpoint() const override;

  const dem::System& system() const { return *system_; }
  const Table& history() const { return history_; }
  // Recorded states: state_name_for_strain(e) for each state strain reached,
  // and "peak" (the state at the record with the largest stress_ratio).
  const std::map<std::string, dem::SystemState>& states() const { return states_; }
  // The axial strain each recorded state was taken at.
  const std::map<std::string, double>& state_axial_strains() const { return state_strain_; }

  double peak_stress_ratio() const { return peak_stress_ratio_; }
  double peak_axial_strain() const { return peak_axial_strain_; }
  double initial_height() const { return initial_height_; }   // m
  double axial_wall_speed() const { return wall_speed_; }     // m/s, each of z- and z+
  std::uint64_t total_steps() const { return total_steps_; }
  std::uint64_t record_steps() const { return record_steps_; }
  // What Eq. 4 uses: d (m) and rho (kg/m^3, density times density_scale).
  // The rate the shear runs at (settings().strain_rate, or the one derived
  // from settings().inertial_number).
  double strain_rate() const { return settings_.strain_rate; }
  double inertial_number_diameter() const { return diameter_; }
  double inertial_number_density() const { return density_; }
  double max_inertial_number() const { return max_inertial_number_; }
  const ShearSettings& settings() const { return settings_; }

  static const std::vector<std::string>& history_columns();
  static const std::vector<std::string>& history_units();

 private:
  void derive_schedule();
  void derive_inertial_scales();
  std::uint64_t next_event_step() const;
  void handle_events();
  void record_row();
  void check_checkpoint_compatible(const ProtocolCheckpoint& c) const;

  ShearSettings settings_;
  std::unique_ptr<dem::System> system_;

  // Fixed at the start (and kept in checkpoints).
  double initial_height_ = 0.0, initial_volume_ = 0.0, initial_time_ = 0.0, wall_speed_ = 0.0;
  // Derived from the settings and the timestep.
  std::uint64_t total_steps_ = 0, record_steps_ = 0;
  std::vector<std::uint64_t> state_steps_;
  double diameter_ = 0.0, density_ = 0.0;

  // Progress.
  std::uint64_t steps_ = 0;
  double peak_stress_ratio_ = -INFINITY, peak_axial_strain_ = 0.0;
  double max_inertial_number_ = 0.0;
  Table history_;
  std::map<std::string, dem::SystemState> states_;
  std::map<std::string, double> state_strain_;
};

}  // namespace triax::protocols
