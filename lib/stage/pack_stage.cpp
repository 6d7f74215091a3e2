#include "stage/pack_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "dem/space_order.hpp"
#include "io/config.hpp"
#include "io/engine_config.hpp"
#include "io/sphere_csv.hpp"
#include "io/state_file.hpp"
#include "io/state_xdmf.hpp"
#include "protocols/pack_protocol.hpp"
#include "protocols/specimen.hpp"
#include "protocols/target_void_ratio_pack.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/checkpointed_run.hpp"
#include "stage/program.hpp"
#include "stage/progress.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"

namespace triax::stage {
namespace {

constexpr const char* kProgram = "triax-pack";
constexpr double inf = std::numeric_limits<double>::infinity();

// The keys that describe a randomly placed specimen; an imported one
// excludes them.
const std::vector<std::string> kPlacementKeys = {
    "specimen.fines_content", "specimen.coarse_diameter_mm", "specimen.size_ratio",
    "specimen.coarse_count",  "specimen.seed",               "specimen.placement_solid_fraction",
    "specimen.fine_count",    "specimen.size_spread",        "specimen.cell_over_d_max"};

struct PackInput {
  std::optional<protocols::SpecimenSpec> spec;  // random placement
  std::optional<std::string> import_csv;        // or spheres from a file
  double import_max_overlap = 0.01;
  protocols::PackSettings settings;
  std::optional<protocols::TargetVoidRatio> target;  // pack.target_void_ratio: a friction search
};

PackInput read_pack_input(io::Config& config) {
  PackInput in;
  in.import_csv = config.get_optional_string("specimen.import_csv");
  if (in.import_csv) {
    for (const std::string& key : kPlacementKeys)
      if (config.has(key))
        throw InputError(config.source() + " (or --set): " + key + " is given together with specimen.import_csv = " +
                         *in.import_csv + "; the imported spheres fix the specimen, remove one of the two");
    in.import_max_overlap = config.get_double("specimen.import_max_overlap", 0.01, io::Range{0, 0.5});
  } else {
    if (config.has("specimen.import_max_overlap"))
      throw InputError(config.source() +
                       " (or --set): specimen.import_max_overlap is only used with specimen.import_csv, which is not given");
    const protocols::SpecimenSpec d;  // the defaults live in one place
    protocols::SpecimenSpec s;
    s.fines_content = config.get_double("specimen.fines_content", d.fines_content, io::Range{0, 1, true, false});
    s.coarse_diameter = io::m_per_mm * config.get_double("specimen.coarse_diameter_mm", d.coarse_diameter / io::m_per_mm,
                                                         io::Range{0, inf, false, false});
    s.size_ratio = config.get_double("specimen.size_ratio", d.size_ratio, io::Range{1, 20});
    s.coarse_count = config.get_int("specimen.coarse_count", d.coarse_count, io::Range{1, 1e8});
    if (config.has("specimen.fine_count"))
      s.fine_count = config.get_int("specimen.fine_count", 0, io::Range{0, 2e9});
    s.fines_content_given = config.has("specimen.fines_content");
    s.size_spread = config.get_double("specimen.size_spread", d.size_spread, io::Range{0, 0.5, true, false});
    if (config.has("specimen.cell_over_d_max")) {
      if (config.has("specimen.coarse_count"))
        throw InputError(config.source() + " (or --set): specimen.coarse_count and specimen.cell_over_d_max are both "
                         "given; the specimen is sized by exactly one of them, remove the other");
      s.cell_over_d_max = config.get_double("specimen.cell_over_d_max", 0, io::Range{2, 1000});
    }
    s.seed = static_cast<std::uint64_t>(
        config.get_int("specimen.seed", static_cast<std::int64_t>(d.seed), io::Range{0, 9007199254740992.0}));
    s.placement_solid_fraction = config.get_double("specimen.placement_solid_fraction", d.placement_solid_fraction,
                                                   io::Range{0, 0.35, false, true});
    try {
      protocols::validate(s);  // the ranges above, and how the keys go together
    } catch (const InputError& e) {
      throw InputError(config.source() + " (or --set): " + e.what());
    }
    in.spec = s;
  }
  const protocols::PackSettings d;
  protocols::PackSettings& p = in.settings;
  p.pressure = io::pa_per_kpa * config.get_double("pack.pressure_kpa", d.pressure / io::pa_per_kpa,
                                                  io::Range{0, inf, false, false});
  p.friction = config.get_double("pack.friction", d.friction, io::Range{0, inf, true, false});
  if (config.has("pack.target_void_ratio")) {
    if (config.has("pack.friction"))
      throw InputError(config.source() + " (or --set): pack.friction is given together with pack.target_void_ratio; "
                       "the search over the packing friction sets it, remove pack.friction");
    const protocols::TargetVoidRatio t;
    in.target = protocols::TargetVoidRatio{
        config.get_double("pack.target_void_ratio", 0, io::Range{0, 10, false, false}),
        config.get_double("pack.target_void_ratio_tolerance", t.tolerance, io::Range{0, 0.1, false, false}),
        config.get_double("pack.target_max_friction", t.max_friction, io::Range{0, 10, false, true}),
        static_cast<int>(config.get_int("pack.target_max_trials", t.max_trials, io::Range{2, 100}))};
  } else {
    for (const char* key : {"pack.target_void_ratio_tolerance", "pack.target_max_friction", "pack.target_max_trials"})
      if (config.has(key))
        throw InputError(config.source() + " (or --set): " + key +
                         " is only used with pack.target_void_ratio, which is not given");
  }
  p.unbalanced_ratio_limit =
      config.get_double("pack.unbalanced_ratio_limit", d.unbalanced_ratio_limit, io::Range{0, 1, false, false});
  p.stress_tolerance = config.get_double("pack.stress_tolerance", d.stress_tolerance, io::Range{0, 1, false, false});
  p.servo_gain = config.get_double("pack.servo_gain", d.servo_gain, io::Range{0, 1, false, true});
  p.precompression_factor =
      config.get_double("pack.precompression_factor", d.precompression_factor, io::Range{1, 1000});
  p.max_steps = static_cast<std::uint64_t>(
      config.get_int("pack.max_steps", static_cast<std::int64_t>(d.max_steps), io::Range{1, 1e12}));
  p.settle_window = static_cast<std::uint64_t>(
      config.get_int("pack.settle_window_steps", static_cast<std::int64_t>(d.settle_window), io::Range{0, 1e9}));
  if (p.settle_window % p.check_interval != 0)
    throw InputError(config.source() + " (or --set): pack.settle_window_steps = " + std::to_string(p.settle_window) +
                     " is not a multiple of the " + std::to_string(p.check_interval) +
                     " steps between equilibrium checks; allowed: 0 (off) or a multiple of " +
                     std::to_string(p.check_interval) + " in [0, 1e9]");
  p.settle_void_ratio_change = config.get_double("pack.settle_void_ratio_change", d.settle_void_ratio_change,
                                                 io::Range{0, 0.1, false, false});
  if (p.settle_window == 0 && config.has("pack.settle_void_ratio_change"))
    throw InputError(config.source() + " (or --set): pack.settle_void_ratio_change is only used with "
                     "pack.settle_window_steps > 0, which is not given");
  return in;
}

// The order the imported spheres are stepped in: along the curve that
// numerics.particle_order names, as placed specimens are (a file's own
// order can make two threads slower than one: issue 14's measurement);
// entry k is the file row of particle k. A pure function of the spheres,
// not of their order in the file (ties go by position), so a shuffled file
// packs to the same bits, and a resumed run finds the same order.
std::vector<std::size_t> import_order(const dem::ParticleSet& file_order, dem::ParticleOrder curve) {
  const double r_max = *std::max_element(file_order.radius.begin(), file_order.radius.end());
  return dem::spatial_order(file_order, 2 * r_max, /*ties_by_position=*/true, curve);
}

// The imported spheres (in import_order) between walls at their bounding
// box, after refusing overlaps beyond the tolerance.
dem::SystemState imported_specimen(const std::string& path, double max_overlap, const dem::Material& material,
                                   const dem::Numerics& numerics) {
  dem::ParticleSet particles = io::read_sphere_csv(path);
  // A specimen is coarse grains with or without fines: its fines content
  // (the documented range [0, 1)) needs at least one coarse sphere.
  if (std::none_of(particles.fraction.begin(), particles.fraction.end(),
                   [](dem::Fraction f) { return f == dem::Fraction::coarse; }))
    throw InputError(path + ": every sphere is a fine (fraction 1 on every row): the fines content would be 1, "
                     "outside the allowed range [0, 1) of specimen.fines_content; mark the coarse spheres with "
                     "fraction 0 (or leave the column out)");
  const protocols::SphereOverlaps o = protocols::find_overlaps(particles, max_overlap);
  if (o.count > 0) {
    std::ostringstream m;
    m.precision(3);
    m << path << ": " << o.count << (o.count == 1 ? " pair of spheres overlaps" : " pairs of spheres overlap")
      << " by more than specimen.import_max_overlap = " << max_overlap
      << " of the smaller radius; the largest: particles " << o.worst.i << " and " << o.worst.j
      << " (0-based, in file order) by " << o.worst_relative << " of the smaller radius";
    throw InputError(m.str());
  }
  dem::SystemState state;
  state.walls = protocols::bounding_box_walls(particles);
  state.particles = dem::reordered(particles, import_order(particles, numerics.particle_order));
  state.material = material;
  state.numerics = numerics;
  return state;
}

// A stop request (SIGINT, SIGTERM) while the spheres are placed.
struct StoppedWhilePlacing {
  std::int64_t placed = 0, total = 0;
};

// Refuses (exit 2) a specimen whose pack cannot fit in this machine's
// memory, before any of it is allocated.
void refuse_what_cannot_fit(const protocols::SpecimenSpec& spec) {
  const protocols::ParticleCounts counts = protocols::particle_counts(spec);
  const double need = protocols::pack_memory_estimate(counts.coarse + counts.fine);
  const std::optional<double> available = available_memory_bytes();
  if (!available || need <= *available) return;
  std::ostringstream m;
  m.precision(3);
  m << "specimen: " << counts.coarse << " coarse + " << counts.fine << " fine particles need about " << need / 1073741824.0
    << " GiB to pack (about 2 KiB a particle: state, neighbour list, checkpoint copy); this machine has "
    << *available / 1073741824.0
    << " GiB available (/proc/meminfo MemAvailable). Use fewer particles (specimen.coarse_count, "
       "specimen.fine_count or specimen.cell_over_d_max)";
  throw InputError(m.str());
}

dem::SystemState placed_specimen(const protocols::SpecimenSpec& spec, const dem::Material& material,
                                 const dem::Numerics& numerics, bool quiet) {
  // Millions of spheres take minutes to place: show it, and stop on request.
  const auto started = std::chrono::steady_clock::now();
  auto last = started;
  const auto progress = [&](std::int64_t placed, std::int64_t total) {
    // Between the first and the last sphere only: a stop asked for before
    // the run stops it after its first chunk of steps, as every stage's.
    if (placed > 0 && placed < total && stop_requested()) throw StoppedWhilePlacing{placed, total};
    const auto now = std::chrono::steady_clock::now();
    if (quiet || placed == total || now - last < std::chrono::seconds(5)) return;
    last = now;
    std::fprintf(stderr, "%s: placing the spheres, %lld of %lld (%.1f %%) | %s so far\n", kProgram,
                 static_cast<long long>(placed), static_cast<long long>(total), 100.0 * placed / total,
                 format_duration(std::chrono::duration<double>(now - started).count()).c_str());
  };
  protocols::PlacedSpecimen placed = protocols::place_random(spec, progress, numerics.particle_order);
  dem::SystemState state;
  state.particles = std::move(placed.particles);
  state.walls = placed.walls;
  state.material = material;
  state.numerics = numerics;
  return state;
}

// exit 2 for a target outside the measured range, 1 for a search that ran
// out of trials; nothing is written either way.
void refuse_unfound_target(const protocols::TargetVoidRatioPack& search, const std::string& out) {
  if (search.found()) return;
  std::ostringstream m;
  m.precision(4);
  const auto& trials = search.trials();
  const protocols::TargetVoidRatio& t = search.target();
  if (search.unreachable() || trials.size() < 2) {
    m << "pack.target_void_ratio = " << t.void_ratio << " is outside the reachable range, measured on this specimen: ["
      << trials.front().void_ratio << " (frictionless, the densest), ";
    if (trials.size() >= 2)
      m << trials[1].void_ratio << " (pack.target_max_friction = " << t.max_friction << ", the loosest)]";
    else
      m << "looser with friction]: nothing denser than the frictionless pack";
    m << ". Nothing was written to " << out;
    throw InputError(m.str());
  }
  m << "pack.target_void_ratio = " << t.void_ratio << " not reached within " << trials.size()
    << " packs (pack.target_max_trials); the trials (friction: void ratio):";
  for (const protocols::PackTrial& trial : trials) m << " " << trial.friction << ": " << trial.void_ratio << ";";
  m << " raise pack.target_void_ratio_tolerance or pack.target_max_trials. Nothing was written to " << out;
  throw std::runtime_error(m.str());
}

// A plain pack, or a search over the packing friction (pack.target_void_ratio).
struct StartedPack {
  std::unique_ptr<protocols::PackProtocol> plain;
  std::unique_ptr<protocols::TargetVoidRatioPack> search;

  protocols::ResumableProtocol& protocol() {
    return search ? static_cast<protocols::ResumableProtocol&>(*search) : *plain;
  }
  // The pack whose state is the result: the search's last trial.
  const protocols::PackProtocol& result() const { return search ? search->last_trial() : *plain; }
};

// Fresh or resumed. Every trial of a search starts from the same specimen,
// rebuilt on resume too: placement is a pure function of the spec, an
// import of the file its hash checks. None when a signal stopped the
// placement (nothing is written then: a rerun places the spheres again).
std::optional<StartedPack> start_pack(const StageOptions& options, const PackInput& input,
                                      const dem::Material& material, const dem::Numerics& numerics,
                                      const std::string& checkpoint_path) {
  const auto initial_specimen = [&] {
    return input.import_csv ? imported_specimen(*input.import_csv, input.import_max_overlap, material, numerics)
                            : placed_specimen(*input.spec, material, numerics, options.quiet);
  };
  StartedPack started;
  try {
    using protocols::ProtocolCheckpoint;
    if (input.target && options.resume) {
      const dem::SystemState initial = initial_specimen();
      started.search = resume_from(checkpoint_path, [&](const ProtocolCheckpoint& c) {
        return std::make_unique<protocols::TargetVoidRatioPack>(initial, c, input.settings, *input.target);
      });
    } else if (input.target) {
      started.search =
          std::make_unique<protocols::TargetVoidRatioPack>(initial_specimen(), input.settings, *input.target);
    } else if (options.resume) {
      started.plain = resume_from(checkpoint_path, [&](const ProtocolCheckpoint& c) {
        return std::make_unique<protocols::PackProtocol>(c, input.settings);
      });
    } else {
      started.plain = std::make_unique<protocols::PackProtocol>(initial_specimen(), input.settings);
    }
  } catch (const StoppedWhilePlacing& stop) {
    std::fprintf(stderr,
                 "%s: stopped while placing the spheres (%lld of %lld placed); nothing was written: the placement is "
                 "a function of the specimen keys alone, so a rerun (without --resume) places them again\n",
                 kProgram, static_cast<long long>(stop.placed), static_cast<long long>(stop.total));
    return std::nullopt;
  }
  return started;
}

// A pack that found no equilibrium within pack.max_steps is an error, and
// nothing is written.
void refuse_unconverged(const protocols::PackProtocol& pack, const std::string& out) {
  if (pack.converged()) return;
  const protocols::PackSettings& s = pack.settings();
  const protocols::PackSummary r = pack.summary();
  std::ostringstream m;
  m.precision(3);
  m << "no equilibrium within pack.max_steps = " << s.max_steps << " steps: unbalanced force ratio "
    << r.unbalanced_ratio << " (pack.unbalanced_ratio_limit = " << s.unbalanced_ratio_limit
    << "), worst wall stress " << 100.0 * r.worst_wall_error << " % off the target (pack.stress_tolerance = "
    << s.stress_tolerance << "); raise pack.max_steps or try another pack.servo_gain. Nothing was written to "
    << out;
  throw std::runtime_error(m.str());
}

// The packed state at "/", its summary attributes, /convergence, the
// search's trials, the import order, and OUT.xdmf beside it.
void write_pack_artifact(const std::string& out, const io::Provenance& provenance, const StartedPack& started,
                         const PackInput& input) {
  const protocols::PackProtocol& pack = started.result();
  const protocols::PackSettings& s = pack.settings();
  const protocols::PackSummary r = pack.summary();
  const dem::System& system = pack.system();
  const dem::SystemState packed = system.state();
  io::ArtifactWriter writer(out, provenance);
  io::write_state(writer, "/", packed, "pack", s.pressure);
  writer.set_attribute("/", "void_ratio", r.void_ratio);
  writer.set_attribute("/", "fines_content", r.fines_content);
  if (input.spec) {
    if (input.spec->fines_content_given) writer.set_attribute("/", "fines_content_target", input.spec->fines_content);
    writer.set_attribute("/", "size_spread", input.spec->size_spread);
    if (input.spec->cell_over_d_max)
      writer.set_attribute("/", "cell_size_over_d_max_target", *input.spec->cell_over_d_max);
  }
  writer.set_attribute("/", "coarse_count", r.coarse_count);
  writer.set_attribute("/", "fine_count", r.fine_count);
  writer.set_attribute("/", "cell_size_over_d_max", r.cell_size_over_d_max);
  writer.set_attribute("/", "unbalanced_ratio", r.unbalanced_ratio);
  writer.set_attribute("/", "mean_wall_stress", r.mean_wall_stress);
  writer.set_attribute("/", "wall_stress_error", r.worst_wall_error);
  writer.set_attribute("/", "mean_coordination", r.mean_coordination);
  writer.set_attribute("/", "pack_steps", r.steps);
  writer.set_attribute("/", "precompression_steps", r.precompression_steps);
  writer.set_attribute("/", "precompression_factor", s.precompression_factor);
  writer.set_attribute("/", "stopped_by", protocols::stop_rule_name(r.stopped_by));
  writer.set_attribute("/", "settle_window_steps", s.settle_window);
  const core::Table trace = pack.convergence();
  writer.write_table("/convergence", trace.columns, trace.rows, trace.units);
  writer.set_attribute("/", "seed", input.spec ? static_cast<std::int64_t>(input.spec->seed) : std::int64_t{-1});
  if (started.search) {
    writer.set_attribute("/", "target_void_ratio", started.search->target().void_ratio);
    std::vector<std::vector<double>> rows;
    for (const protocols::PackTrial& t : started.search->trials())
      rows.push_back({t.friction, t.void_ratio, static_cast<double>(t.steps)});
    writer.write_table("/void_ratio_search", {"friction", "void_ratio", "steps"}, rows, {"1", "1", "1"});
  }
  writer.set_attribute("/", "timestep", system.timestep());
  writer.set_attribute("/", "density_scale", system.numerics().density_scale);
  writer.set_attribute("/", "specimen_source", input.import_csv ? "import" : "random");
  if (input.import_csv) {
    // The user's numbering survives the reordering: particle k was row
    // import_row[k] (0-based, header not counted) of the file.
    const std::vector<std::size_t> order =
        import_order(io::read_sphere_csv(*input.import_csv), system.numerics().particle_order);
    writer.write_int32s("/particles/import_row", {order.size()}, std::vector<std::int32_t>(order.begin(), order.end()),
                        "1");
  }
  // The ParaView view once the artifact is complete, before it is moved into
  // place (as triax-micro does): a reader that finds OUT finds OUT.xdmf.
  io::write_xdmf_beside(out, io::state_xdmf_grids("root", "/", packed));
  writer.commit();
}

// The summary on stdout, one "key: value" per line after the first.
void print_pack_summary(const std::string& out, const protocols::PackProtocol& pack, const PackInput& input) {
  const protocols::PackSettings& s = pack.settings();
  const protocols::PackSummary r = pack.summary();
  std::printf("%s: packed %lld coarse + %lld fine particles at %.4g kPa in %llu steps\n", kProgram,
              static_cast<long long>(r.coarse_count), static_cast<long long>(r.fine_count), s.pressure / 1e3,
              static_cast<unsigned long long>(r.steps));
  std::printf("void_ratio: %.6f\nfines_content: %.6f\ncoarse_count: %lld\nfine_count: %lld\n", r.void_ratio,
              r.fines_content, static_cast<long long>(r.coarse_count), static_cast<long long>(r.fine_count));
  if (input.spec && input.spec->fines_content_given)
    std::printf("fines_content_target: %.6f\n", input.spec->fines_content);
  if (input.spec && input.spec->cell_over_d_max)
    std::printf("cell_size_over_d_max_target: %.4f\n", *input.spec->cell_over_d_max);
  std::printf("cell_size_over_d_max: %.4f\nunbalanced_ratio: %.3e\nmean_wall_stress_kpa: %.6g\n",
              r.cell_size_over_d_max, r.unbalanced_ratio, r.mean_wall_stress / 1e3);
  std::printf("mean_coordination: %.4f\nprecompression_steps: %llu\nstopped_by: %s\nwritten: %s\n",
              r.mean_coordination, static_cast<unsigned long long>(r.precompression_steps),
              protocols::stop_rule_name(r.stopped_by), out.c_str());
}

}  // namespace

int run_pack_stage(const StageOptions& options) {
  const auto started_at = std::chrono::steady_clock::now();
  const int threads = use_threads(options.threads);
  if (!options.inputs.empty())
    throw InputError("--in is not used by triax-pack: to start from given spheres set specimen.import_csv");
  check_output_path(options.out, "the packed specimen's HDF5 file", options.inputs);

  io::Config config = load_config(options.config_path, options.sets);
  const PackInput input = read_pack_input(config);
  const dem::Material material = io::read_material(config);
  const dem::Numerics numerics = io::read_numerics(config);
  config.require_all_used(other_sections({"specimen", "pack"}));
  if (input.spec) refuse_what_cannot_fit(*input.spec);

  std::vector<std::string> input_paths;
  if (input.import_csv) input_paths.push_back(*input.import_csv);
  const io::Provenance provenance = make_provenance(kProgram, config, input_paths);
  const std::string checkpoint_path = io::checkpoint_path_for(options.out);
  refuse_forgotten_checkpoint(checkpoint_path, options.resume, options.fresh);
  if (options.resume) check_resume(checkpoint_path, provenance);
  install_stop_handlers();
  std::optional<StartedPack> started = start_pack(options, input, material, numerics, checkpoint_path);
  if (!started) return 3;

  const CheckpointedRun run = run_with_checkpoints(kProgram, started->protocol(), options, checkpoint_path, provenance);
  if (run.stopped) return 3;
  refuse_unconverged(started->result(), options.out);
  if (started->search) refuse_unfound_target(*started->search, options.out);

  write_pack_artifact(options.out, provenance, *started, input);
  remove_checkpoint(checkpoint_path);
  // The wall time from the stage's start: the placement counts too.
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_at).count();
  write_stage_run_record(options, threads, seconds, run.steps, started->protocol(), started->result().system());
  print_pack_summary(options.out, started->result(), input);
  return 0;
}

}  // namespace triax::stage
