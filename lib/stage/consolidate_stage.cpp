#include "stage/consolidate_stage.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/input_error.hpp"
#include "dem/measurements.hpp"
#include "io/config.hpp"
#include "io/engine_config.hpp"
#include "io/state_file.hpp"
#include "io/state_xdmf.hpp"
#include "protocols/consolidate_protocol.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/checkpointed_run.hpp"
#include "stage/program.hpp"
#include "stage/settings_keys.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"

namespace triax::stage {
namespace {

constexpr const char* kProgram = "triax-consolidate";

// Exact (to tell apart values that differ in the last digit).
std::string number_text(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string kpa_text(double pressure) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", pressure / io::pa_per_kpa);
  return buffer;
}

protocols::ConsolidationSettings read_settings(io::Config& config, double friction) {
  protocols::ConsolidationSettings s;
  std::vector<double> default_kpa;
  for (const double p : protocols::study_confining_pressures()) default_kpa.push_back(p / io::pa_per_kpa);
  const std::vector<double> kpa = config.get_double_list("consolidate.pressures_kpa", default_kpa,
                                                         io::Range{0.0, 1e9, false, true}, true);
  s.pressures.clear();
  for (const double p : kpa) s.pressures.push_back(p * io::pa_per_kpa);
  s.friction = friction;
  s.unbalanced_limit = config.get_double("consolidate.unbalanced_ratio_limit", 1e-4, io::Range{0.0, 1.0, false, false});
  s.stress_tolerance = config.get_double("consolidate.stress_tolerance", 0.005, io::Range{0.0, 1.0, false, false});
  s.gain_factor = config.get_double("consolidate.servo_gain", 0.5, io::Range{0.0, 1.0, false, true});
  s.max_steps_per_pressure =
      static_cast<std::uint64_t>(config.get_int("consolidate.max_steps_per_pressure", 5000000, io::Range{1.0, 1e12}));
  return s;
}

// The input state's own pressure: its label, or (a state from another tool
// without one) the mean of its measured wall stresses.
double own_pressure(const io::StateLabel& label, const dem::SystemState& state) {
  if (label.confining_pressure > 0) return label.confining_pressure;
  double mean = 0.0;
  for (int w = 0; w < dem::kWallCount; ++w) mean += state.walls.stress(w) / dem::kWallCount;
  return mean;
}

void check_material(const std::string& in_path, const dem::Material& config, const dem::Material& state) {
  const auto same = [&](const char* key, double from_config, double from_state, double unit) {
    if (from_config != from_state)
      throw InputError(std::string(key) + " = " + number_text(from_config / unit) + " differs from " + in_path +
                       "'s " + number_text(from_state / unit) +
                       ": give every stage the material the specimen was made with");
  };
  same("material.density_kg_m3", config.density, state.density, 1.0);
  same("material.stiffness_mpa", config.stiffness_per_radius, state.stiffness_per_radius, io::pa_per_mpa);
  same("material.wall_stiffness_n_m", config.wall_stiffness, state.wall_stiffness, 1.0);
  if (config.stiffness_reading != state.stiffness_reading)
    throw InputError(std::string("material.stiffness_reading = ") + dem::stiffness_reading_name(config.stiffness_reading) +
                     " differs from " + in_path + "'s " + dem::stiffness_reading_name(state.stiffness_reading) +
                     ": give every stage the material the specimen was made with");
}

// The consolidate.*, material.* and numerics.* keys, read and validated.
struct ConsolidationKeys {
  dem::Material material;
  dem::Numerics numerics;
  protocols::ConsolidationSettings settings;
};

ConsolidationKeys read_consolidation_keys(io::Config& config) {
  ConsolidationKeys k;
  k.material = io::read_material(config);
  k.numerics = io::read_numerics(config);
  k.settings = read_settings(config, k.material.friction);
  config.require_all_used(other_sections({"consolidate"}));
  // The keys read_settings took each field from.
  static const KeyOfField keys = {{"pressures", "consolidate.pressures_kpa"},
                                  {"friction", "material.friction"},
                                  {"unbalanced_limit", "consolidate.unbalanced_ratio_limit"},
                                  {"stress_tolerance", "consolidate.stress_tolerance"},
                                  {"gain_factor", "consolidate.servo_gain"},
                                  {"max_steps_per_pressure", "consolidate.max_steps_per_pressure"}};
  with_keys(keys, config.source(), [&] { protocols::validate(k.settings); });
  return k;
}

// The input's specimen state at "/" (read_state names the file if it is
// not one), refused when the first pressure is below its own, with this
// run's material and numerics.
dem::SystemState read_start_state(const std::string& in_path, const ConsolidationKeys& k) {
  dem::SystemState start = io::read_state(in_path, "/");
  const io::StateLabel label = io::read_state_label(in_path, "/");
  const double start_pressure = own_pressure(label, start);
  if (k.settings.pressures.front() < start_pressure * (1 - 1e-12))
    throw InputError("consolidate.pressures_kpa[0] = " + kpa_text(k.settings.pressures.front()) +
                     " is below the pressure of " + in_path + " (" + kpa_text(start_pressure) +
                     " kPa): the allowed range is [" + kpa_text(start_pressure) +
                     ", inf) kPa, the consolidation only raises the stress");
  check_material(in_path, k.material, start.material);
  start.material = k.material;
  start.numerics = k.numerics;
  return start;
}

// Fresh from the start state, or resumed from the checkpoint.
std::unique_ptr<protocols::ConsolidationProtocol> start_consolidation(const StageOptions& options,
                                                                      const dem::SystemState& start,
                                                                      const ConsolidationKeys& k,
                                                                      const std::string& checkpoint_path,
                                                                      const io::Provenance& provenance) {
  if (!options.resume) return std::make_unique<protocols::ConsolidationProtocol>(start, k.settings);
  check_resume(checkpoint_path, provenance);
  return resume_from(checkpoint_path, [&](const protocols::ProtocolCheckpoint& checkpoint) {
    return std::make_unique<protocols::ConsolidationProtocol>(checkpoint, k.settings);
  });
}

// /consolidation, a state per pressure under /states, the root's labels,
// and OUT.xdmf beside it.
void write_consolidation_artifact(const std::string& out, const io::Provenance& provenance,
                                  const protocols::ConsolidationProtocol& protocol,
                                  const protocols::ConsolidationSettings& settings) {
  const dem::System& system = protocol.system();
  const core::Table& table = protocol.table();
  io::ArtifactWriter writer(out, provenance);
  writer.write_table("/consolidation", table.columns, table.rows, table.units);
  std::vector<io::XdmfGrid> grids;
  for (const double pressure : settings.pressures) {
    const std::string name = protocols::consolidated_state_name(pressure);
    const dem::SystemState& state = protocol.states().at(name);
    io::write_state(writer, "/states/" + name, state, "consolidate", pressure);
    for (io::XdmfGrid& g : io::state_xdmf_grids(name, "/states/" + name, state)) grids.push_back(std::move(g));
  }
  writer.set_attribute("/", "stage", "consolidate");  // as every artifact's root says what made it
  writer.set_attribute("/", "fines_content", dem::fraction_census(system.particles()).fines_content);
  writer.set_attribute("/", "friction", settings.friction);
  writer.set_attribute("/", "timestep", system.timestep());
  writer.set_attribute("/", "density_scale", system.numerics().density_scale);
  // The ParaView view once the artifact is complete, before it is moved into
  // place (as triax-micro does): a reader that finds OUT finds OUT.xdmf.
  io::write_xdmf_beside(out, grids);
  writer.commit();
}

// One line of totals and a row per pressure on stdout.
void print_consolidation_summary(const std::string& out, const protocols::ConsolidationProtocol& protocol,
                                 const protocols::ConsolidationSettings& settings) {
  const dem::System& system = protocol.system();
  std::printf("%s: %zu particles, friction %g, timestep %.4g s, %llu steps\n", kProgram, system.particles().size(),
              settings.friction, system.timestep(), static_cast<unsigned long long>(protocol.steps_taken()));
  std::printf("%14s %10s %12s %8s %10s %10s\n", "pressure_kpa", "void_ratio", "skeleton_e", "Z", "unbalanced",
              "steps");
  for (const auto& row : protocol.table().rows)
    std::printf("%14.6g %10.5f %12.5f %8.4f %10.2e %10.0f\n", row[0] / io::pa_per_kpa, row[1], row[2], row[3], row[6],
                row[7]);
  std::printf("wrote %s\n", out.c_str());
}

}  // namespace

int run_consolidate_stage(const StageOptions& options) {
  const int threads = use_threads(options.threads);
  io::Config config = load_config(options.config_path, options.sets);
  if (options.inputs.size() != 1)
    throw InputError("--in: " + std::string(kProgram) + " reads exactly one specimen state, got " +
                     std::to_string(options.inputs.size()));
  check_output_path(options.out, "the consolidation's HDF5 file", options.inputs);
  const std::string& in_path = options.inputs.front();
  const ConsolidationKeys k = read_consolidation_keys(config);
  // Checked on resume too: a resumed run refuses what a fresh one would.
  const dem::SystemState start = read_start_state(in_path, k);

  const io::Provenance provenance = make_provenance(kProgram, config, {in_path});
  const std::string checkpoint_path = io::checkpoint_path_for(options.out);
  refuse_forgotten_checkpoint(checkpoint_path, options.resume, options.fresh);
  const std::unique_ptr<protocols::ConsolidationProtocol> protocol =
      start_consolidation(options, start, k, checkpoint_path, provenance);

  install_stop_handlers();
  const CheckpointedRun run = run_with_checkpoints(kProgram, *protocol, options, checkpoint_path, provenance);
  if (run.stopped) return 3;

  write_consolidation_artifact(options.out, provenance, *protocol, k.settings);
  remove_checkpoint(checkpoint_path);
  write_stage_run_record(options, threads, run.wall_seconds, run.steps, *protocol, protocol->system());
  print_consolidation_summary(options.out, *protocol, k.settings);
  return 0;
}

}  // namespace triax::stage
