#include "stage/shear_stage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/input_error.hpp"
#include "dem/measurements.hpp"
#include "io/engine_config.hpp"
#include "io/state_file.hpp"
#include "io/state_xdmf.hpp"
#include "protocols/shear_protocol.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/checkpointed_run.hpp"
#include "stage/program.hpp"
#include "stage/settings_keys.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"

namespace triax::stage {
namespace {

constexpr const char* kProgram = "triax-shear";
constexpr const char* kPressureKey = "shear.confining_pressure_kpa";
constexpr double kPressureMatch = 1e-9;  // relative
constexpr double inf = std::numeric_limits<double>::infinity();

// A state the input offers: its group and its confining pressure (Pa).
struct OfferedState {
  std::string group;
  double pressure = 0.0;
};

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The consolidated states of a consolidation artifact (/states/<Pa>), or
// the single state at "/" of a state file. InputError naming the file if
// it is neither.
std::vector<OfferedState> offered_states(const std::string& path) {
  std::vector<std::string> names;
  try {
    names = io::list_groups(path, "/states");
  } catch (const InputError&) {
    // No /states group (or no readable file): a single state, which
    // read_state below checks and, if need be, refuses by name.
  }
  std::vector<OfferedState> out;
  for (const std::string& name : names) {
    if (!all_digits(name)) continue;  // e.g. a shear artifact's /states/peak
    const std::string group = "/states/" + name;
    out.push_back({group, io::read_state_label(path, group).confining_pressure});
  }
  if (!out.empty()) {
    std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.pressure < b.pressure; });
    return out;
  }
  (void)io::read_state(path, "/");  // "FILE: /particles/radius is missing: not a specimen state"
  return {{"/", io::read_state_label(path, "/").confining_pressure}};
}

std::string list_kpa(const std::vector<OfferedState>& states) {
  std::ostringstream text;
  for (std::size_t k = 0; k < states.size(); ++k)
    text << (k ? ", " : "") << states[k].pressure / io::pa_per_kpa;
  return text.str() + " kPa";
}

void warn_if_material_differs(const std::string& input, const dem::Material& state, const dem::Material& now) {
  const auto differs = [](double a, double b) { return std::abs(a - b) > 1e-12 * std::max(std::abs(a), std::abs(b)); };
  if (differs(state.stiffness_per_radius, now.stiffness_per_radius) ||
      differs(state.wall_stiffness, now.wall_stiffness) || differs(state.density, now.density) ||
      state.stiffness_reading != now.stiffness_reading)
    std::cerr << kProgram << ": warning: " << input
              << " was made with another density, stiffness or stiffness reading than material.* gives; the shear uses material.*\n";
}

void warn_inertial(double inertial_number, double limit, const char* when, const protocols::ShearProtocol& shear) {
  std::fprintf(stderr,
               "%s: warning: inertial number I = %.3g %s exceeds shear.max_inertial_number = %.3g (rate %.3g 1/s, "
               "d = %.4g mm, rho = %.4g kg/m^3 with density_scale): the shear is not quasi-static; lower "
               "shear.strain_rate_per_s\n",
               kProgram, inertial_number, when, limit, shear.strain_rate(),
               shear.inertial_number_diameter() * 1e3, shear.inertial_number_density());
}

// The settings the shear.* keys (and material.*, numerics.*) give, and the
// input's state that the confining pressure picks.
struct ShearKeys {
  protocols::ShearSettings settings;
  dem::Material material;
  dem::Numerics numerics;
  double max_inertial = 0.0;  // shear.max_inertial_number: above it, a warning
  OfferedState state;
};

// The key each protocol field is read from, for its SettingsErrors.
const KeyOfField& shear_keys_of_fields() {
  static const KeyOfField keys = {{"confining_pressure", kPressureKey},
                                  {"strain_rate", "shear.strain_rate_per_s"},
                                  {"inertial_number", "shear.inertial_number"},
                                  {"final_axial_strain", "shear.final_axial_strain"},
                                  {"record_interval_strain", "shear.record_interval_strain"},
                                  {"state_strains", "shear.state_strains"},
                                  {"servo_gain", "shear.servo_gain"},
                                  {"servo_max_wall_travel", "shear.servo_max_wall_travel"}};
  return keys;
}

ShearKeys read_shear_keys(io::Config& config, const std::string& input) {
  ShearKeys k;
  k.settings.final_axial_strain = config.get_double("shear.final_axial_strain", 0.20, io::Range{0, 0.9, false, true});
  const double final_strain = k.settings.final_axial_strain;
  k.settings.record_interval_strain = config.get_double("shear.record_interval_strain", final_strain / 500.0,
                                                        io::Range{0, final_strain, false, true});
  std::vector<double> default_strains;
  for (double e : {0.01, 0.05, 0.1, 0.2})
    if (e <= final_strain) default_strains.push_back(e);
  k.settings.state_strains = config.get_double_list("shear.state_strains", default_strains,
                                                    io::Range{0, final_strain, false, true}, true);
  k.settings.servo_gain = config.get_double("shear.servo_gain", 0.5, io::Range{0, 1, false, true});
  // Above it a warning says the shear is not quasi-static (a reduced demo
  // may accept 1e-3 on purpose and say so here).
  k.max_inertial =
      config.get_double("shear.max_inertial_number", kQuasiStaticInertialNumber, io::Range{0, 1, false, true});
  k.settings.servo_max_wall_travel = config.get_double("shear.servo_max_wall_travel", 1e-3, io::Range{0, 1, false, true});
  k.material = io::read_material(config);
  k.numerics = io::read_numerics(config);

  // The confining pressure picks the input's state; its default (one state
  // offered) comes from the input, and is recorded like any other value.
  const std::vector<OfferedState> offered = offered_states(input);
  const bool pressure_given = config.has(kPressureKey);
  if (pressure_given || offered.size() == 1)
    k.settings.confining_pressure =
        io::pa_per_kpa * config.get_double(kPressureKey, offered.front().pressure / io::pa_per_kpa,
                                           io::Range{0, inf, false, false});
  // The rate: shear.strain_rate_per_s, or by default the schedule's rate at
  // this confining pressure (Table 4), recorded as the key's value.
  const std::vector<double> schedule_kpa = config.get_double_list(
      "shear.strain_rate_schedule_kpa", protocols::kTable4PressuresKpa, io::Range{0, inf, true, false}, true);
  const std::vector<double> schedule_rates = config.get_double_list(
      "shear.strain_rate_schedule_per_s", protocols::kTable4StrainRates, io::Range{0, inf, false, false}, false);
  if (schedule_kpa.empty() || schedule_kpa.size() != schedule_rates.size())
    throw InputError(config.source() + " (or --set): shear.strain_rate_schedule_kpa and shear.strain_rate_schedule_per_s "
                     "must be lists of the same length, at least 1 (got " + std::to_string(schedule_kpa.size()) +
                     " and " + std::to_string(schedule_rates.size()) + ")");
  // Or from a fixed inertial number, which replaces the schedule (the
  // protocol derives the rate from the specimen's Eq. 4 diameter).
  if (config.has("shear.inertial_number") && config.has("shear.strain_rate_per_s"))
    throw InputError(config.source() + " (or --set): shear.inertial_number and shear.strain_rate_per_s both set; "
                     "give one (the rate follows from the inertial number)");
  k.settings.inertial_number = config.get_double("shear.inertial_number", 0.0, io::Range{0, 1, false, true});
  k.settings.strain_rate = config.get_double(
      "shear.strain_rate_per_s",
      protocols::scheduled_strain_rate(schedule_kpa, schedule_rates, k.settings.confining_pressure / io::pa_per_kpa),
      io::Range{0, inf, false, false});
  config.require_all_used(other_sections({"shear"}));
  if (!pressure_given && offered.size() > 1)
    throw InputError(input + " holds " + std::to_string(offered.size()) + " states; set " + kPressureKey +
                     " to one of " + list_kpa(offered));
  const OfferedState* chosen = nullptr;
  for (const OfferedState& s : offered)
    if (std::abs(s.pressure - k.settings.confining_pressure) <= kPressureMatch * k.settings.confining_pressure)
      chosen = &s;
  if (!chosen) {
    std::ostringstream m;
    m << input << ": no state at " << kPressureKey << " = " << k.settings.confining_pressure / io::pa_per_kpa
      << " (within 1e-9 relative); the file holds " << list_kpa(offered);
    throw InputError(m.str());
  }
  k.state = *chosen;
  with_keys(shear_keys_of_fields(), config.source(), [&] { protocols::validate(k.settings); });
  return k;
}

// The protocol, from the chosen state or from the checkpoint of a stopped run.
std::unique_ptr<protocols::ShearProtocol> start_shear(const StageOptions& options, const io::Config& config,
                                                      const std::string& input, const ShearKeys& k,
                                                      const std::string& checkpoint_path,
                                                      const io::Provenance& provenance) {
  const KeyOfField& keys = shear_keys_of_fields();
  if (options.resume) {
    check_resume(checkpoint_path, provenance);
    return with_keys(keys, config.source(), [&] {
      return resume_from(checkpoint_path, [&](const protocols::ProtocolCheckpoint& checkpoint) {
        return std::make_unique<protocols::ShearProtocol>(checkpoint, k.settings);
      });
    });
  }
  dem::SystemState start = io::read_state(input, k.state.group);
  warn_if_material_differs(input, start.material, k.material);
  start.material = k.material;
  start.numerics = k.numerics;
  // The protocol may still refuse a field given the specimen (a rate that
  // needs more than 9e15 steps).
  return with_keys(keys, config.source(), [&] { return std::make_unique<protocols::ShearProtocol>(start, k.settings); });
}

// The artifact: the history, the test's attributes and its states, with
// the ParaView view beside it.
void write_shear_artifact(const std::string& out, const io::Provenance& provenance,
                          const protocols::ShearProtocol& shear, const ShearKeys& k) {
  const dem::System& system = shear.system();
  const dem::FractionCensus census = dem::fraction_census(system.particles());
  io::ArtifactWriter writer(out, provenance);
  const core::Table& history = shear.history();
  writer.write_table("/history", history.columns, history.rows, history.units);
  writer.set_attribute("/", "stage", "shear");
  writer.set_attribute("/", "input_group", k.state.group);
  writer.set_attribute("/", "peak_stress_ratio", shear.peak_stress_ratio());
  writer.set_attribute("/", "peak_axial_strain", shear.peak_axial_strain());
  writer.set_attribute("/", "confining_pressure", k.settings.confining_pressure);
  writer.set_attribute("/", "fines_content", census.fines_content);
  writer.set_attribute("/", "coarse_count", census.coarse);
  writer.set_attribute("/", "fine_count", census.fine);
  writer.set_attribute("/", "strain_rate", shear.strain_rate());
  writer.set_attribute("/", "inertial_number_target", k.settings.inertial_number);
  writer.set_attribute("/", "final_axial_strain", k.settings.final_axial_strain);
  writer.set_attribute("/", "timestep", system.timestep());
  writer.set_attribute("/", "critical_timestep", system.critical_timestep());
  writer.set_attribute("/", "density_scale", system.numerics().density_scale);
  writer.set_attribute("/", "friction", system.material().friction);
  writer.set_attribute("/", "initial_height", shear.initial_height());
  writer.set_attribute("/", "axial_wall_speed", shear.axial_wall_speed());
  writer.set_attribute("/", "total_steps", shear.total_steps());
  writer.set_attribute("/", "record_steps", shear.record_steps());
  writer.set_attribute("/", "inertial_number_diameter", shear.inertial_number_diameter());
  writer.set_attribute("/", "inertial_number_density", shear.inertial_number_density());
  writer.set_attribute("/", "max_inertial_number", shear.max_inertial_number());
  writer.set_attribute("/", "servo_gain", k.settings.servo_gain);
  std::vector<io::XdmfGrid> grids;
  for (const auto& [name, state] : shear.states()) {
    const std::string group = "/states/" + name;
    io::write_state(writer, group, state, "shear", k.settings.confining_pressure);
    writer.set_attribute(group, "axial_strain", shear.state_axial_strains().at(name));
    for (io::XdmfGrid& g : io::state_xdmf_grids(name, group, state)) grids.push_back(std::move(g));
  }
  // The ParaView view once the artifact is complete, before it is moved into
  // place (as triax-micro does): a reader that finds OUT finds OUT.xdmf.
  io::write_xdmf_beside(out, grids);
  writer.commit();
}

// What the run gives, as `key: value` lines on stdout.
void print_shear_summary(const std::string& out, const protocols::ShearProtocol& shear, const ShearKeys& k) {
  const core::Table& history = shear.history();
  const std::vector<double>& last = history.rows.back();
  const auto column = [&](const char* name) {
    const auto it = std::find(history.columns.begin(), history.columns.end(), name);
    return last[static_cast<std::size_t>(it - history.columns.begin())];
  };
  std::printf("%s: wrote %s: %zu rows, %zu states, %llu steps of %llu particles\n", kProgram, out.c_str(),
              history.rows.size(), shear.states().size(), static_cast<unsigned long long>(shear.total_steps()),
              static_cast<unsigned long long>(shear.particle_count()));
  std::printf("confining_pressure_kpa: %.6g\npeak_stress_ratio: %.4f\npeak_axial_strain: %.4f\n",
              k.settings.confining_pressure / io::pa_per_kpa, shear.peak_stress_ratio(), shear.peak_axial_strain());
  std::printf("final_axial_strain: %.4f\nfinal_volumetric_strain: %.4f\nfinal_void_ratio: %.4f\n",
              column("axial_strain"), column("volumetric_strain"), column("void_ratio"));
  std::printf("max_inertial_number: %.3g\n", shear.max_inertial_number());
}

}  // namespace

int run_shear_stage(const StageOptions& options) {
  const int threads = use_threads(options.threads);
  io::Config config = load_config(options.config_path, options.sets);
  if (options.inputs.size() != 1)
    throw InputError("--in: triax-shear takes exactly one input (a consolidation artifact or a state file), got " +
                     std::to_string(options.inputs.size()));
  check_output_path(options.out, "the shear test's HDF5 file", options.inputs);
  const std::string& input = options.inputs.front();
  const ShearKeys k = read_shear_keys(config, input);

  const io::Provenance provenance = make_provenance(kProgram, config, {input});
  const std::string checkpoint_path = io::checkpoint_path_for(options.out);
  refuse_forgotten_checkpoint(checkpoint_path, options.resume, options.fresh);
  install_stop_handlers();
  const std::unique_ptr<protocols::ShearProtocol> shear =
      start_shear(options, config, input, k, checkpoint_path, provenance);
  bool warned = false;
  if (!options.resume && shear->max_inertial_number() > k.max_inertial) {
    warn_inertial(shear->max_inertial_number(), k.max_inertial, "at the start", *shear);
    warned = true;
  }

  const CheckpointedRun run = run_with_checkpoints(kProgram, *shear, options, checkpoint_path, provenance);
  if (run.stopped) return 3;
  if (!warned && shear->max_inertial_number() > k.max_inertial)
    warn_inertial(shear->max_inertial_number(), k.max_inertial, "(largest recorded)", *shear);

  write_shear_artifact(options.out, provenance, *shear, k);
  remove_checkpoint(checkpoint_path);
  write_stage_run_record(options, threads, run.wall_seconds, run.steps, *shear, shear->system());
  print_shear_summary(options.out, *shear, k);
  return 0;
}

}  // namespace triax::stage
