#include "protocols/consolidate_protocol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <set>
#include <stdexcept>

#include "analysis/rattlers.hpp"
#include "core/input_error.hpp"
#include "dem/measurements.hpp"
#include "protocols/settings_error.hpp"

namespace triax::protocols {
namespace {

constexpr const char* kProtocol = "consolidate";
constexpr const char* kTable = "consolidation";

std::string kpa_text(double pressure) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g kPa", pressure / 1e3);
  return buffer;
}

std::string number_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

[[noreturn]] void refuse_checkpoint(const std::string& what) {
  throw InputError("not a checkpoint of this consolidation: " + what);
}

double required_scalar(const ProtocolCheckpoint& c, const std::string& name) {
  if (c.scalars.count(name) == 0) refuse_checkpoint("scalar " + name + " is missing");
  return c.scalar(name);
}

// A counter stored as a double: a whole number in [0, 2^53].
std::uint64_t required_count(const ProtocolCheckpoint& c, const std::string& name) {
  const double v = required_scalar(c, name);
  if (!(v >= 0 && v <= 9007199254740992.0 && v == std::floor(v)))
    refuse_checkpoint("scalar " + name + " = " + number_text(v) + " is not a whole number of steps or targets");
  return static_cast<std::uint64_t>(v);
}

}  // namespace

std::vector<double> study_confining_pressures() {
  return {10e3, 20e3, 50e3, 100e3, 200e3, 300e3, 400e3, 600e3, 800e3, 1000e3};
}

std::string consolidated_state_name(double pressure) { return std::to_string(std::llround(pressure)); }

const std::vector<std::string>& consolidation_columns() {
  static const std::vector<std::string> columns = {
      "pressure",           "void_ratio",       "skeleton_void_ratio", "coordination_number",
      "rattler_fraction_fines", "mechanical_coordination_number", "unbalanced_ratio", "steps",
      "mean_wall_stress"};
  return columns;
}

const std::vector<std::string>& consolidation_units() {
  static const std::vector<std::string> units = {"Pa", "1", "1", "1", "1", "1", "1", "1", "Pa"};
  return units;
}

void validate(const ConsolidationSettings& s) {
  if (s.pressures.empty()) throw SettingsError("pressures", "is empty: at least one confining pressure is needed");
  std::set<std::string> names;
  for (std::size_t k = 0; k < s.pressures.size(); ++k) {
    const double p = s.pressures[k];
    const std::string element = "element " + std::to_string(k) + " (" + number_text(p / 1e3) + " kPa)";
    if (!(std::isfinite(p) && p > 0 && p <= 1e12))
      throw SettingsError("pressures", element + " is outside the allowed range (0, 1e9] kPa");
    if (k > 0 && !(p > s.pressures[k - 1]))
      throw SettingsError("pressures", "must be strictly increasing: " + element + " is not above element " +
                                           std::to_string(k - 1) + " (" + number_text(s.pressures[k - 1] / 1e3) +
                                           " kPa)");
    if (std::llround(p) < 1)
      throw SettingsError("pressures", element + " is below 0.0005 kPa: the state names are whole numbers of Pa");
    if (!names.insert(consolidated_state_name(p)).second)
      throw SettingsError("pressures", element + " rounds to the same whole number of Pa (" +
                                           consolidated_state_name(p) + ") as another: the states would share a name");
  }
  const auto in_open_unit = [](double v) { return v > 0 && v < 1; };
  const auto outside = [](double v, const char* range) {
    return number_text(v) + " is outside the allowed range " + range;
  };
  if (!(s.friction >= 0 && std::isfinite(s.friction))) throw SettingsError("friction", outside(s.friction, "[0, inf)"));
  if (!in_open_unit(s.unbalanced_limit)) throw SettingsError("unbalanced_limit", outside(s.unbalanced_limit, "(0, 1)"));
  if (!in_open_unit(s.stress_tolerance)) throw SettingsError("stress_tolerance", outside(s.stress_tolerance, "(0, 1)"));
  if (!(s.gain_factor > 0 && s.gain_factor <= 1)) throw SettingsError("gain_factor", outside(s.gain_factor, "(0, 1]"));
  if (s.max_steps_per_pressure < 1) throw SettingsError("max_steps_per_pressure", "0 is outside the allowed range [1, 1e12]");
  if (s.check_interval < 1) throw SettingsError("check_interval", "must be at least 1");
  if (!(s.max_wall_travel_per_step > 0 && std::isfinite(s.max_wall_travel_per_step)))
    throw SettingsError("max_wall_travel_per_step", "must be in (0, inf)");
}

ConsolidationProtocol::ConsolidationProtocol(const dem::SystemState& start, const ConsolidationSettings& settings)
    : settings_(settings) {
  validate(settings_);
  system_ = std::make_unique<dem::System>(start);
  system_->set_friction(settings_.friction);
  table_.columns = consolidation_columns();
  table_.units = consolidation_units();
  start_compression();
}

ConsolidationProtocol::ConsolidationProtocol(const ProtocolCheckpoint& c, const ConsolidationSettings& settings)
    : settings_(settings) {
  validate(settings_);
  if (c.protocol != kProtocol) refuse_checkpoint("its protocol is '" + c.protocol + "', not '" + kProtocol + "'");
  const std::uint64_t count = required_count(c, "pressure_count");
  if (count != settings_.pressures.size())
    refuse_checkpoint("it has " + std::to_string(count) + " target pressures, the settings " +
                      std::to_string(settings_.pressures.size()));
  index_ = required_count(c, "pressure_index");
  if (index_ > count) refuse_checkpoint("pressure_index is beyond the last target");
  const std::uint64_t steps = required_count(c, "compression_steps");
  if (!done()) {
    const double target = required_scalar(c, "target_stress");
    if (target != settings_.pressures[index_])
      refuse_checkpoint("its current target is " + kpa_text(target) + ", the settings' " +
                        kpa_text(settings_.pressures[index_]));
  }

  const auto table = c.tables.find(kTable);
  if (table == c.tables.end()) refuse_checkpoint(std::string("table ") + kTable + " is missing");
  table_ = table->second;
  if (table_.columns != consolidation_columns()) refuse_checkpoint("the columns of its table differ");
  if (table_.rows.size() != index_)
    refuse_checkpoint("its table has " + std::to_string(table_.rows.size()) + " rows for " + std::to_string(index_) +
                      " targets reached");
  for (std::size_t k = 0; k < index_; ++k) {
    const std::string name = consolidated_state_name(settings_.pressures[k]);
    const auto state = c.states.find(name);
    if (state == c.states.end()) refuse_checkpoint("the state " + name + " is missing");
    states_.emplace(name, state->second);
  }
  if (c.states.size() != index_) refuse_checkpoint("it holds states of targets not yet reached");

  // The walls already hold the current target's servo settings.
  system_ = std::make_unique<dem::System>(c.system);
  if (system_->material().friction != settings_.friction)
    refuse_checkpoint("its friction is " + number_text(system_->material().friction) + ", the settings' " +
                      number_text(settings_.friction));
  if (!done()) compression_.emplace(compression_settings(), steps);
}

CompressionSettings ConsolidationProtocol::compression_settings() const {
  return CompressionSettings{.target_stress = settings_.pressures[index_],
                             .stress_tolerance = settings_.stress_tolerance,
                             .unbalanced_limit = settings_.unbalanced_limit,
                             .gain_factor = settings_.gain_factor,
                             .max_wall_travel_per_step = settings_.max_wall_travel_per_step,
                             .max_steps = settings_.max_steps_per_pressure,
                             .check_interval = settings_.check_interval};
}

void ConsolidationProtocol::start_compression() {
  compression_.reset();
  if (done()) return;
  // Sets the six walls' servo targets: part of the System's state from now on.
  compression_.emplace(*system_, compression_settings());
}

void ConsolidationProtocol::record_equilibrium() {
  const double pressure = settings_.pressures[index_];
  const analysis::SkeletonSummary s = analysis::skeleton_summary(*system_);
  const CompressionProgress& last = compression_->last();
  table_.rows.push_back({pressure, s.void_ratio, s.skeleton_void_ratio, s.mean_coordination, s.rattler_fraction_fines,
                         s.mechanical_coordination, last.unbalanced_ratio, static_cast<double>(compression_->steps()),
                         last.mean_stress});
  states_.emplace(consolidated_state_name(pressure), system_->state());
  ++index_;
  start_compression();
}

bool ConsolidationProtocol::advance(std::uint64_t steps) {
  std::uint64_t left = steps;
  while (!done() && left > 0) {
    const std::uint64_t before = compression_->steps();
    compression_->advance(*system_, left);
    const std::uint64_t taken = compression_->steps() - before;
    left = taken >= left ? 0 : left - taken;
    if (compression_->converged()) {
      record_equilibrium();
    } else if (compression_->finished()) {
      const CompressionProgress& last = compression_->last();
      throw std::runtime_error(
          "no equilibrium at " + kpa_text(settings_.pressures[index_]) + " (consolidate.pressures_kpa[" +
          std::to_string(index_) + "]) after " + std::to_string(compression_->steps()) +
          " steps (consolidate.max_steps_per_pressure = " + std::to_string(settings_.max_steps_per_pressure) +
          (compression_->steps() > settings_.max_steps_per_pressure
               ? ", rounded up to whole checks of " + std::to_string(settings_.check_interval) + " steps"
               : std::string()) +
          "): unbalanced ratio " +
          number_text(last.unbalanced_ratio) + " (limit " + number_text(settings_.unbalanced_limit) +
          "), worst wall stress error " + number_text(100 * last.worst_wall_error) + " % (tolerance " +
          number_text(100 * settings_.stress_tolerance) + " %)");
    }
  }
  return done();
}

double ConsolidationProtocol::fraction_done() const {
  const double n = static_cast<double>(settings_.pressures.size());
  if (done()) return 1.0;
  // Within a target: a rough share that approaches 1 as steps accumulate
  // (the steps a target needs are not known in advance).
  const double s = static_cast<double>(compression_->steps());
  return (static_cast<double>(index_) + s / (s + 20000.0)) / n;
}

std::string ConsolidationProtocol::progress_text() const {
  const std::size_t n = settings_.pressures.size();
  if (done()) return "consolidated at " + std::to_string(n) + " pressures up to " + kpa_text(settings_.pressures.back());
  char buffer[256];
  const CompressionProgress& last = compression_->last();
  if (last.steps == 0) {  // not measured yet at this target (just started, or resumed)
    std::snprintf(buffer, sizeof buffer, "pressure %zu/%zu: %s, starting", index_ + 1, n,
                  kpa_text(settings_.pressures[index_]).c_str());
    return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "pressure %zu/%zu: %s, wall stress %.4g kPa, unbalanced ratio %.2e",
                index_ + 1, n, kpa_text(settings_.pressures[index_]).c_str(), last.mean_stress / 1e3,
                last.unbalanced_ratio);
  return buffer;
}

std::uint64_t ConsolidationProtocol::steps_taken() const {
  static const std::size_t steps_column = static_cast<std::size_t>(
      std::find(consolidation_columns().begin(), consolidation_columns().end(), "steps") -
      consolidation_columns().begin());
  std::uint64_t total = compression_ ? compression_->steps() : 0;
  for (const auto& row : table_.rows) total += static_cast<std::uint64_t>(row[steps_column]);
  return total;
}

ProtocolCheckpoint ConsolidationProtocol::checkpoint() const {
  ProtocolCheckpoint c;
  c.protocol = kProtocol;
  c.system = system_->state();
  c.scalars["pressure_index"] = static_cast<double>(index_);
  c.scalars["pressure_count"] = static_cast<double>(settings_.pressures.size());
  c.scalars["compression_steps"] = compression_ ? static_cast<double>(compression_->steps()) : 0.0;
  c.scalars["target_stress"] = done() ? 0.0 : settings_.pressures[index_];
  c.tables[kTable] = table_;
  c.states = states_;
  return c;
}

}  // namespace triax::protocols
