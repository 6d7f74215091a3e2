#include "protocols/shear_protocol.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "analysis/subnetworks.hpp"
#include "core/input_error.hpp"
#include "dem/measurements.hpp"
#include "protocols/settings_error.hpp"

namespace triax::protocols {
namespace {

// The /history columns, in order; record_row() fills them by these indices.
enum Column : std::size_t {
  c_step,
  c_time,
  c_axial_strain,
  c_volumetric_strain,
  c_sigma_axial,
  c_sigma_lateral,
  c_sigma_x,
  c_sigma_y,
  c_lateral_stress_error,
  c_p,
  c_q,
  c_stress_ratio,
  c_p_contacts,
  c_q_contacts,
  c_stress_ratio_contacts,
  c_p_ball_ball,
  c_stress_ratio_ball_ball,
  c_stress_ratio_cc,
  c_stress_ratio_cf,
  c_stress_ratio_ff,
  c_stress_ratio_walls,
  c_stress_ratio_cc_von_mises,
  c_stress_ratio_cf_von_mises,
  c_stress_ratio_ff_von_mises,
  c_stress_ratio_walls_von_mises,
  c_coordination_number,
  c_void_ratio,
  c_unbalanced_ratio,
  c_inertial_number,
  c_count
};

// The /history columns: one row per record, SI units.
struct ColumnSpec {
  const char* name;
  const char* units;
  const char* meaning;
};
constexpr ColumnSpec kColumns[c_count] = {
    {"step", "1", "shear steps since the start"},
    {"time", "s", "since the shear start"},
    {"axial_strain", "1", "(H0 - H) / H0"},
    {"volumetric_strain", "1", "(V0 - V) / V0, positive = contraction"},
    {"sigma_axial", "Pa", "walls: s_z (Eq. 1)"},
    {"sigma_lateral", "Pa", "walls: (s_x + s_y) / 2 (Eq. 1)"},
    {"sigma_x", "Pa", "mean of the x pair of walls"},
    {"sigma_y", "Pa", "mean of the y pair of walls"},
    {"lateral_stress_error", "1", "max over the four lateral walls of |s_w / s_c - 1|"},
    {"p", "Pa", "walls: (s_a + 2 s_c) / 3 (Eq. 2)"},
    {"q", "Pa", "walls: s_a - s_c (Eq. 2)"},
    {"stress_ratio", "1", "walls: q / p (Eq. 2)"},
    {"p_contacts", "Pa", "the Love-Weber tensor with the wall contacts (dem::contact_stress total)"},
    {"q_contacts", "Pa", "its axial deviator"},
    {"stress_ratio_contacts", "1", "q_contacts / p_contacts"},
    {"p_ball_ball", "Pa", "the ball-ball part of the tensor alone"},
    {"stress_ratio_ball_ball", "1", "its own q / p"},
    {"stress_ratio_cc", "1", "axial-deviator eta^k = q^k / p_contacts of the coarse-coarse contacts"},
    {"stress_ratio_cf", "1", "the same, coarse-fine (the four sum to stress_ratio_contacts)"},
    {"stress_ratio_ff", "1", "the same, fine-fine"},
    {"stress_ratio_walls", "1", "the same, ball-wall"},
    {"stress_ratio_cc_von_mises", "1", "sqrt(3/2 s:s) / p_contacts of the coarse-coarse part"},
    {"stress_ratio_cf_von_mises", "1", "the same, coarse-fine"},
    {"stress_ratio_ff_von_mises", "1", "the same, fine-fine"},
    {"stress_ratio_walls_von_mises", "1", "the same, ball-wall"},
    {"coordination_number", "1", "mean contacts per particle, walls included"},
    {"void_ratio", "1", "(V - V_s) / V_s"},
    {"unbalanced_ratio", "1",
     "mean |unbalanced force| / mean |contact force|; NaN in the row at step 0 (no force evaluated yet)"},
    {"inertial_number", "1",
     "I = rate d / sqrt(p / rho) (Eq. 4), d the mean of the mean coarse and fine diameters, rho the (scaled) "
     "density used for stepping"},
};

constexpr const char* kProtocol = "shear";
constexpr const char* kPeak = "peak";
const std::string kStrainOf = "axial_strain_of_";

void require(bool ok, const char* field, const std::string& what) {
  if (!ok) throw SettingsError(field, what);
}

double min_radius(const dem::ParticleSet& ps) {
  return ps.radius.empty() ? 0.0 : *std::min_element(ps.radius.begin(), ps.radius.end());
}

}  // namespace

void validate(const ShearSettings& s) {
  require(s.confining_pressure > 0 && std::isfinite(s.confining_pressure), "confining_pressure", "must be in (0, inf) Pa");
  require(s.strain_rate > 0 && std::isfinite(s.strain_rate), "strain_rate", "must be in (0, inf) 1/s");
  require(s.inertial_number >= 0 && s.inertial_number <= 1, "inertial_number", "must be in [0, 1] (0: the strain rate)");
  require(s.final_axial_strain > 0 && s.final_axial_strain <= 0.9, "final_axial_strain", "must be in (0, 0.9]");
  require(s.record_interval_strain > 0 && s.record_interval_strain <= s.final_axial_strain, "record_interval_strain",
          "must be in (0, final axial strain]");
  for (std::size_t k = 0; k < s.state_strains.size(); ++k) {
    require(s.state_strains[k] > 0 && s.state_strains[k] <= s.final_axial_strain, "state_strains",
            "must be in (0, final axial strain]");
    require(k == 0 || s.state_strains[k] > s.state_strains[k - 1], "state_strains", "must be strictly increasing");
  }
  require(s.servo_gain > 0 && s.servo_gain <= 1, "servo_gain", "must be in (0, 1]");
  require(s.servo_max_wall_travel > 0 && s.servo_max_wall_travel <= 1, "servo_max_wall_travel", "must be in (0, 1]");
}

std::string state_name_for_strain(double strain) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "axial_strain_%g", strain);
  return buffer;
}

const std::vector<std::string>& ShearProtocol::history_columns() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const ColumnSpec& c : kColumns) v.emplace_back(c.name);
    return v;
  }();
  return names;
}

const std::vector<std::string>& ShearProtocol::history_units() {
  static const std::vector<std::string> units = [] {
    std::vector<std::string> v;
    for (const ColumnSpec& c : kColumns) v.emplace_back(c.units);
    return v;
  }();
  return units;
}

double scheduled_strain_rate(const std::vector<double>& pressures_kpa, const std::vector<double>& rates, double p_kpa) {
  std::size_t k = 0;
  while (k + 1 < pressures_kpa.size() && pressures_kpa[k + 1] <= p_kpa) ++k;
  return rates[k];
}

ShearProtocol::ShearProtocol(const dem::SystemState& start, const ShearSettings& settings) : settings_(settings) {
  validate(settings_);
  system_ = std::make_unique<dem::System>(start);
  dem::Walls& walls = system_->walls();
  initial_height_ = walls.length(2);
  initial_volume_ = walls.volume();
  initial_time_ = system_->time();
  derive_inertial_scales();
  // Lateral walls: servo at the confining pressure; axial walls: constant
  // speed towards each other (set once, kept by the engine and in states).
  const double cap = settings_.servo_max_wall_travel * min_radius(system_->particles()) / system_->timestep();
  for (int w = 0; w < 4; ++w)
    walls.control[w] = dem::WallControl{true, settings_.confining_pressure, settings_.servo_gain, cap};
  wall_speed_ = 0.5 * settings_.strain_rate * initial_height_;
  walls.control[4] = dem::WallControl{};
  walls.control[5] = dem::WallControl{};
  walls.velocity[4] = +wall_speed_;
  walls.velocity[5] = -wall_speed_;
  history_.columns = history_columns();
  history_.units = history_units();
  derive_schedule();
  handle_events();  // the row (and possibly the peak state) at step 0
}

ShearProtocol::ShearProtocol(const ProtocolCheckpoint& c, const ShearSettings& settings) : settings_(settings) {
  validate(settings_);
  check_checkpoint_compatible(c);
  system_ = std::make_unique<dem::System>(c.system);
  initial_height_ = c.scalar("initial_height");
  initial_volume_ = c.scalar("initial_volume");
  initial_time_ = c.scalar("initial_time");
  wall_speed_ = c.scalar("axial_wall_speed");
  steps_ = static_cast<std::uint64_t>(c.scalar("steps"));
  peak_stress_ratio_ = c.scalar("peak_stress_ratio");
  peak_axial_strain_ = c.scalar("peak_axial_strain");
  history_ = c.tables.at("history");
  states_ = c.states;
  for (const auto& entry : states_) state_strain_[entry.first] = c.scalar(kStrainOf + entry.first);
  derive_inertial_scales();
  derive_schedule();
  if (static_cast<double>(total_steps_) != c.scalar("total_steps") ||
      static_cast<double>(record_steps_) != c.scalar("record_steps"))
    throw InputError("shear checkpoint: made with another schedule (settings or timestep differ)");
  for (const auto& row : history_.rows) max_inertial_number_ = std::max(max_inertial_number_, row[c_inertial_number]);
}

void ShearProtocol::check_checkpoint_compatible(const ProtocolCheckpoint& c) const {
  if (c.protocol != kProtocol)
    throw InputError("checkpoint is of protocol '" + c.protocol + "', not '" + kProtocol + "'");
  const auto it = c.tables.find("history");
  if (it == c.tables.end() || it->second.columns != history_columns())
    throw InputError("shear checkpoint: its history table has other columns");
}

void ShearProtocol::derive_schedule() {
  // Strain per step: both walls move v dt, so H shrinks by 2 v dt = rate H0 dt.
  const double strain_per_step = settings_.strain_rate * system_->timestep();
  const auto steps_for = [&](double strain) {
    const double n = std::round(strain / strain_per_step);
    if (!(n < 9.0e15)) throw SettingsError("strain_rate", "needs more than 9e15 steps to the final strain; raise it");
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(n));
  };
  total_steps_ = steps_for(settings_.final_axial_strain);
  record_steps_ = std::min(total_steps_, steps_for(settings_.record_interval_strain));
  state_steps_.clear();
  for (double e : settings_.state_strains) state_steps_.push_back(std::min(total_steps_, steps_for(e)));
}

void ShearProtocol::derive_inertial_scales() {
  const dem::ParticleSet& ps = system_->particles();
  double sum[2] = {0.0, 0.0};
  std::size_t count[2] = {0, 0};
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const int f = ps.fraction[p] == dem::Fraction::fine ? 1 : 0;
    sum[f] += 2.0 * ps.radius[p];
    ++count[f];
  }
  // Eq. 4: d is the mean of the coarse and fine diameters (either alone
  // when the specimen has only one fraction).
  double d = 0.0;
  int fractions = 0;
  for (int f = 0; f < 2; ++f)
    if (count[f] > 0) {
      d += sum[f] / static_cast<double>(count[f]);
      ++fractions;
    }
  diameter_ = fractions > 0 ? d / fractions : 0.0;
  density_ = system_->material().density * system_->numerics().density_scale;
  if (settings_.inertial_number > 0) {
    if (!(diameter_ > 0)) throw SettingsError("inertial_number", "needs particles to set the rate (the specimen has none)");
    settings_.strain_rate = settings_.inertial_number * std::sqrt(settings_.confining_pressure / density_) / diameter_;
  }
}

std::uint64_t ShearProtocol::next_event_step() const {
  std::uint64_t next = std::min(total_steps_, (steps_ / record_steps_ + 1) * record_steps_);
  for (const std::uint64_t s : state_steps_)
    if (s > steps_) next = std::min(next, s);
  return next;
}

bool ShearProtocol::advance(std::uint64_t steps) {
  std::uint64_t budget = steps;
  while (!done() && budget > 0) {
    const std::uint64_t n = std::min(budget, next_event_step() - steps_);
    system_->run(n);
    steps_ += n;
    budget -= n;
    handle_events();
  }
  return done();
}

void ShearProtocol::handle_events() {
  if (steps_ % record_steps_ == 0 || steps_ == total_steps_) record_row();
  const double strain = (initial_height_ - system_->walls().length(2)) / initial_height_;
  for (std::size_t k = 0; k < state_steps_.size(); ++k)
    if (state_steps_[k] == steps_) {
      const std::string name = state_name_for_strain(settings_.state_strains[k]);
      states_[name] = system_->state();
      state_strain_[name] = strain;
    }
}

void ShearProtocol::record_row() {
  const dem::System& s = *system_;
  const dem::Walls& w = s.walls();
  std::vector<double> row(c_count, 0.0);
  row[c_step] = static_cast<double>(steps_);
  row[c_time] = s.time() - initial_time_;
  const double strain = (initial_height_ - w.length(2)) / initial_height_;
  row[c_axial_strain] = strain;
  row[c_volumetric_strain] = (initial_volume_ - w.volume()) / initial_volume_;
  row[c_sigma_x] = w.axis_stress(0);
  row[c_sigma_y] = w.axis_stress(1);
  row[c_sigma_axial] = w.axis_stress(2);
  row[c_sigma_lateral] = 0.5 * (row[c_sigma_x] + row[c_sigma_y]);
  double lateral_error = 0.0;
  for (int k = 0; k < 4; ++k)
    lateral_error = std::max(lateral_error, std::abs(w.stress(k) / settings_.confining_pressure - 1.0));
  row[c_lateral_stress_error] = lateral_error;
  const dem::StressInvariants walls = dem::wall_invariants(w);
  row[c_p] = walls.p;
  row[c_q] = walls.q;
  row[c_stress_ratio] = walls.stress_ratio;

  const dem::ContactStress cs = dem::contact_stress(s);
  const dem::StressInvariants total = dem::invariants(cs.total);
  const dem::StressInvariants ball_ball = dem::invariants(cs.ball_ball);
  row[c_p_contacts] = total.p;
  row[c_q_contacts] = total.q;
  row[c_stress_ratio_contacts] = total.stress_ratio;
  row[c_p_ball_ball] = ball_ball.p;
  row[c_stress_ratio_ball_ball] = ball_ball.stress_ratio;
  const auto ratios = analysis::subnetwork_stress_ratios(analysis::subnetwork_stress(s), total.p);
  using analysis::Subnetwork;
  const auto at = [&](Subnetwork k) { return ratios[static_cast<int>(k)]; };
  row[c_stress_ratio_cc] = at(Subnetwork::coarse_coarse).axial;
  row[c_stress_ratio_cf] = at(Subnetwork::coarse_fine).axial;
  row[c_stress_ratio_ff] = at(Subnetwork::fine_fine).axial;
  row[c_stress_ratio_walls] = at(Subnetwork::walls).axial;
  row[c_stress_ratio_cc_von_mises] = at(Subnetwork::coarse_coarse).von_mises;
  row[c_stress_ratio_cf_von_mises] = at(Subnetwork::coarse_fine).von_mises;
  row[c_stress_ratio_ff_von_mises] = at(Subnetwork::fine_fine).von_mises;
  row[c_stress_ratio_walls_von_mises] = at(Subnetwork::walls).von_mises;

  row[c_coordination_number] = dem::mean_coordination_number(s);
  row[c_void_ratio] = dem::void_ratio(s);
  // Before the first step no force has been evaluated: not a measurement.
  row[c_unbalanced_ratio] = steps_ == 0 ? std::numeric_limits<double>::quiet_NaN() : dem::unbalanced_force_ratio(s);
  row[c_inertial_number] = walls.p > 0 ? settings_.strain_rate * diameter_ / std::sqrt(walls.p / density_)
                                       : std::numeric_limits<double>::infinity();
  max_inertial_number_ = std::max(max_inertial_number_, row[c_inertial_number]);
  history_.rows.push_back(std::move(row));

  if (walls.stress_ratio > peak_stress_ratio_) {
    peak_stress_ratio_ = walls.stress_ratio;
    peak_axial_strain_ = strain;
    states_[kPeak] = s.state();
    state_strain_[kPeak] = strain;
  }
}

double ShearProtocol::fraction_done() const {
  return static_cast<double>(steps_) / static_cast<double>(total_steps_);
}

std::string ShearProtocol::progress_text() const {
  const std::vector<double>& last = history_.rows.back();
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "axial strain %.2f %%, stress ratio %.3f, eps_v %.2f %%",
                100.0 * last[c_axial_strain], last[c_stress_ratio], 100.0 * last[c_volumetric_strain]);
  return buffer;
}

ProtocolCheckpoint ShearProtocol::checkpoint() const {
  ProtocolCheckpoint c;
  c.protocol = kProtocol;
  c.system = system_->state();
  c.scalars["initial_height"] = initial_height_;
  c.scalars["initial_volume"] = initial_volume_;
  c.scalars["initial_time"] = initial_time_;
  c.scalars["axial_wall_speed"] = wall_speed_;
  c.scalars["steps"] = static_cast<double>(steps_);
  c.scalars["total_steps"] = static_cast<double>(total_steps_);
  c.scalars["record_steps"] = static_cast<double>(record_steps_);
  c.scalars["peak_stress_ratio"] = peak_stress_ratio_;
  c.scalars["peak_axial_strain"] = peak_axial_strain_;
  for (const auto& [name, strain] : state_strain_) c.scalars[kStrainOf + name] = strain;
  c.tables["history"] = history_;
  c.states = states_;
  return c;
}

}  // namespace triax::protocols
