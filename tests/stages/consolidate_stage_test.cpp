// triax-consolidate: the consolidation path of a small packed specimen, its
// states, resume and thread independence byte for byte, and bad input.
#include "core/run_program.hpp"
#include "stage/consolidate_stage.hpp"
#include "stage/fit_stage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "dem/measurements.hpp"
#include "dem/system.hpp"
#include "io/hdf5.hpp"
#include "io/state_file.hpp"
#include "io/text_file.hpp"
#include "io/xdmf_check.hpp"
#include "protocols/isotropic_compression.hpp"
#include "protocols/specimen.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/program.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"
#include "process_dir.hpp"

namespace triax::stage {
namespace {

namespace fs = std::filesystem;

// The consolidation every physics test looks at: friction 0.5 restored at
// the packing pressure, then two steps up.
const std::vector<double> kPressuresKpa = {10, 30, 100};
const std::string kPressuresSet = "consolidate.pressures_kpa=[10, 30, 100]";
constexpr double kUnbalancedLimit = 1e-4;  // the default of consolidate.unbalanced_ratio_limit

// Per process, each test making its own inputs (process_dir.hpp).
const fs::path& process_dir() {
  static const testing::ProcessDir dir("consolidate_stage_test");
  return dir.path();
}

fs::path test_dir(const std::string& name) {
  const fs::path dir = process_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// The input, made here rather than by triax-pack: f_c = 0.1 with 30 coarse
// spheres at R = 4 (213 fines), placed at random and compressed without
// friction to 10 kPa, as PHYSICS.md's Protocol 1 does.
struct PackedInput {
  std::string path;
  double fines_content = 0.0;  // what the integer counts give
  std::size_t particles = 0;
};

const PackedInput& packed_input() {
  static const PackedInput input = [] {
    PackedInput made;
    stage::use_threads(1);  // the machine is shared; the runs below set their own count
    made.path = (test_dir("input") / "pack.h5").string();
    protocols::SpecimenSpec spec;
    spec.fines_content = 0.1;
    spec.coarse_count = 30;
    spec.size_ratio = 4.0;
    spec.seed = 11;
    const protocols::PlacedSpecimen placed = protocols::place_random(spec);
    made.fines_content = placed.counts.fines_content;
    made.particles = placed.particles.size();
    dem::Material material;
    material.friction = 0.0;
    dem::System system(placed.particles, placed.walls, material, dem::Numerics{});
    protocols::CompressionSettings settings;
    settings.target_stress = 10e3;
    settings.unbalanced_limit = 1e-3;
    const protocols::CompressionResult result = protocols::compress_isotropically(system, settings);
    if (!result.converged) throw std::runtime_error("consolidate_stage_test: the test input did not reach 10 kPa");
    io::ArtifactWriter writer(made.path, io::Provenance{"triax-test-pack", "test", "", {}});
    io::write_state(writer, "/", system.state(), "pack", 10e3);
    writer.commit();
    return made;
  }();
  return input;
}

// For the bad-input tests, which must not wait for a packing: eight spheres
// as placed (loose, at rest, touching nothing), labelled a pack at 10 kPa.
const std::string& loose_input() {
  static const std::string path = [] {
    const std::string made = (test_dir("loose_input") / "loose.h5").string();
    protocols::SpecimenSpec spec;
    spec.coarse_count = 8;
    spec.placement_solid_fraction = 0.1;  // eight spheres do not fit at the default 0.25
    const protocols::PlacedSpecimen placed = protocols::place_random(spec);
    const dem::System system(placed.particles, placed.walls, dem::Material{}, dem::Numerics{});
    io::ArtifactWriter writer(made, io::Provenance{"triax-test-pack", "test", "", {}});
    io::write_state(writer, "/", system.state(), "pack", 10e3);
    writer.commit();
    return made;
  }();
  return path;
}

StageOptions options_for(const std::string& out, std::vector<std::string> sets = {kPressuresSet},
                         const std::string& input = packed_input().path) {
  StageOptions o;
  o.inputs = {input};
  o.out = out;
  o.sets = std::move(sets);
  o.threads = 1;
  o.quiet = true;
  o.checkpoint_seconds = -1;  // only when stopped
  return o;
}

struct Outcome {
  int status = -1;
  std::string errors;  // stderr
};

// As the executable would: through run_program's exit status contract.
Outcome run_stage(const StageOptions& options) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  Outcome outcome;
  outcome.status = core::run_program("triax-consolidate", [&] { return run_consolidate_stage(options); });
  outcome.errors = ::testing::internal::GetCapturedStderr();
  ::testing::internal::GetCapturedStdout();
  return outcome;
}

// The uninterrupted one-thread run that the others are compared with.
const std::string& reference_run() {
  static const std::string path = [] {
    const std::string out = (test_dir("reference") / "consolidation.h5").string();
    const Outcome outcome = run_stage(options_for(out));
    if (outcome.status != 0) throw std::runtime_error("consolidate_stage_test: reference run failed: " + outcome.errors);
    return out;
  }();
  return path;
}

double root_double_attribute(const std::string& path, const std::string& name) {
  const io::hdf5::Id file(io::hdf5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path),
                          H5Fclose);
  return io::hdf5::read_double_attribute(file.get(), name);
}

std::size_t column(const core::Table& table, const std::string& name) {
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    if (table.columns[c] == name) return c;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(ConsolidateStage, VoidRatioFallsWithPressureAndEveryStateHoldsItsPressure) {
  const std::string& out = reference_run();
  const core::Table table = io::read_table(out, "/consolidation");
  ASSERT_EQ(table.rows.size(), kPressuresKpa.size());
  const std::size_t pressure = column(table, "pressure"), e = column(table, "void_ratio"),
                    ubf = column(table, "unbalanced_ratio"), e_skel = column(table, "skeleton_void_ratio");
  EXPECT_EQ(table.units[pressure], "Pa");
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    const double p = kPressuresKpa[k] * 1e3;
    EXPECT_EQ(table.rows[k][pressure], p);
    // Compression with friction only closes the packing: e strictly falls.
    if (k > 0) {
      EXPECT_LT(table.rows[k][e], table.rows[k - 1][e]) << "at " << kPressuresKpa[k] << " kPa";
    }
    // Rattlers' volume counts as void (study Eq. 5): e* >= e.
    EXPECT_GE(table.rows[k][e_skel], table.rows[k][e]);
    EXPECT_LT(table.rows[k][ubf], kUnbalancedLimit);

    const std::string group = "/states/" + std::to_string(std::llround(p));
    const dem::SystemState state = io::read_state(out, group);
    const io::StateLabel label = io::read_state_label(out, group);
    EXPECT_EQ(label.stage, "consolidate");
    EXPECT_EQ(label.confining_pressure, p);
    EXPECT_EQ(state.material.friction, 0.5);
    // Equilibrium (PHYSICS.md): every wall within 0.5 % of the target.
    for (int w = 0; w < dem::kWallCount; ++w)
      EXPECT_NEAR(state.walls.stress(w) / p, 1.0, 0.005) << group << " wall " << w;
    // e = (V - V_s) / V_s recomputed from the stored box and radii.
    double vs = 0.0;
    for (const double r : state.particles.radius) vs += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    EXPECT_NEAR(table.rows[k][e], (state.walls.volume() - vs) / vs, 1e-12);
    // The stored state is at rest, not just labelled so: one step on, the
    // unbalanced force ratio is still of the order of the limit.
    dem::System resumed(state);
    resumed.step();
    EXPECT_LT(dem::unbalanced_force_ratio(resumed), 2 * kUnbalancedLimit) << group;
  }
  // The specimen's own fines content, exact for its integer counts.
  EXPECT_NEAR(root_double_attribute(out, "fines_content"), packed_input().fines_content, 1e-12);
  EXPECT_EQ(root_double_attribute(out, "friction"), 0.5);
}

// Beside the artifact, its ParaView view: every state's particles and
// contacts, every reference resolving to a dataset of the declared shape
// and type.
TEST(ConsolidateStage, WritesAnXdmfViewOfEveryStateBesideIt) {
  const std::string& out = reference_run();
  const fs::path xdmf = io::sibling_path(out, ".xdmf");
  ASSERT_TRUE(fs::exists(xdmf));
  const std::string text = bytes_of(xdmf.string());
  for (const double kpa : kPressuresKpa) {
    const std::string name = std::to_string(std::llround(kpa * 1e3));
    EXPECT_NE(text.find("<Grid Name=\"" + name + "\""), std::string::npos) << name;
    EXPECT_NE(text.find("<Grid Name=\"" + name + " contacts\""), std::string::npos) << name;  // a packed state touches
    EXPECT_NE(text.find(":/states/" + name + "/contacts/pairs"), std::string::npos) << name;
  }
  const std::vector<std::string> problems = io::testing::xdmf_problems(xdmf);
  EXPECT_TRUE(problems.empty()) << io::testing::xdmf_problem_text(problems);
}

TEST(ConsolidateStage, ResumedRunEqualsUninterruptedByteForByte) {
  const fs::path dir = test_dir("resume");
  const std::string out = (dir / "consolidation.h5").string();
  const std::string checkpoint = io::checkpoint_path_for(out);
  StageOptions options = options_for(out);
  int stops = 0;
  bool stopped_mid_pressure_with_rows = false;
  Outcome outcome;
  // A stop request before each run stops it after its first chunk of steps.
  for (;;) {
    stage::request_stop();
    outcome = run_stage(options);
    stage::clear_stop_request();
    if (outcome.status != 3) break;
    ++stops;
    ASSERT_TRUE(fs::exists(checkpoint));
    const protocols::ProtocolCheckpoint c = stage::read_checkpoint(checkpoint);
    const double reached = c.scalars.at("pressure_index");
    if (reached >= 1 && reached < static_cast<double>(kPressuresKpa.size()) && c.scalars.at("compression_steps") > 0) {
      stopped_mid_pressure_with_rows = true;
      EXPECT_EQ(static_cast<double>(c.tables.at("consolidation").rows.size()), reached);
      EXPECT_EQ(static_cast<double>(c.states.size()), reached);
    }
    if (stops == 1) {
      // A checkpoint made with other parameters is refused, naming it.
      StageOptions other = options;
      other.resume = true;
      other.sets = {"consolidate.pressures_kpa=[10, 30, 200]"};
      const Outcome refused = run_stage(other);
      EXPECT_EQ(refused.status, 2);
      EXPECT_NE(refused.errors.find(checkpoint), std::string::npos) << refused.errors;
    }
    options.resume = true;
    ASSERT_LT(stops, 200) << "the run never finishes";
  }
  ASSERT_EQ(outcome.status, 0) << outcome.errors;
  EXPECT_GE(stops, 2);
  EXPECT_TRUE(stopped_mid_pressure_with_rows);
  EXPECT_FALSE(fs::exists(checkpoint)) << "a finished run removes its checkpoint";
  EXPECT_EQ(bytes_of(out), bytes_of(reference_run()));
}

TEST(ConsolidateStage, OneThreadEqualsTwoThreadsByteForByte) {
  const dem::ScopedParallelMinimum threaded(0);  // the specimen is small
  const std::string out = (test_dir("threads") / "consolidation.h5").string();
  StageOptions options = options_for(out);
  options.threads = 2;
  const Outcome outcome = run_stage(options);
  ASSERT_EQ(outcome.status, 0) << outcome.errors;
  EXPECT_EQ(bytes_of(out), bytes_of(reference_run()));
}

// The root says what made it, as every artifact's does, so that a stage
// given the wrong artifact can name it: triax-fit on a consolidation says
// "consolidate", not "not a triax artifact" (issue 16, item 7).
TEST(ConsolidateStage, TheArtifactNamesItsStageAndFitSaysWhichItGot) {
  const std::string& out = reference_run();
  EXPECT_EQ(io::read_string_attribute(out, "/", "stage"), "consolidate");
  StageOptions o;
  o.inputs = {out};
  o.out = (test_dir("fit_on_consolidation") / "fit.h5").string();
  o.quiet = true;
  ::testing::internal::CaptureStderr();
  const int status = core::run_program("triax-fit", [&] { return run_fit_stage(o); });
  const std::string errors = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(status, 2);
  EXPECT_NE(errors.find("a \"consolidate\" artifact, not a shear test"), std::string::npos) << errors;
}

TEST(ConsolidateStage, PressuresNotIncreasingAreRefused) {
  const std::string out = (test_dir("not_increasing") / "consolidation.h5").string();
  const Outcome outcome = run_stage(options_for(out, {"consolidate.pressures_kpa=[10, 50, 20]"}, loose_input()));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find("consolidate.pressures_kpa"), std::string::npos) << outcome.errors;
  EXPECT_NE(outcome.errors.find("strictly increasing"), std::string::npos) << outcome.errors;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ConsolidateStage, PressureBelowTheInputsOwnIsRefused) {
  const std::string out = (test_dir("below_input") / "consolidation.h5").string();
  const Outcome outcome = run_stage(options_for(out, {"consolidate.pressures_kpa=[5, 10]"}, loose_input()));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find("consolidate.pressures_kpa"), std::string::npos) << outcome.errors;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ConsolidateStage, FileThatIsNotAStateIsRefusedNamingIt) {
  const fs::path dir = test_dir("not_a_state");
  const std::string text = (dir / "notes.h5").string();
  write_text(text, "not a specimen\n");
  const std::string table_only = (dir / "table_only.h5").string();  // HDF5, but no state at /
  {
    io::ArtifactWriter writer(table_only, io::Provenance{"triax-test", "test", "", {}});
    writer.write_table("/consolidation", {"pressure"}, {{1e4}}, {"Pa"});
    writer.commit();
  }
  for (const std::string& input : {text, table_only}) {
    const StageOptions options = options_for((dir / "consolidation.h5").string(), {kPressuresSet}, input);
    const Outcome outcome = run_stage(options);
    EXPECT_EQ(outcome.status, 2) << input;
    EXPECT_NE(outcome.errors.find(input), std::string::npos) << outcome.errors;
  }
  EXPECT_FALSE(fs::exists(dir / "consolidation.h5"));
}

TEST(ConsolidateStage, AnotherStiffnessReadingThanTheSpecimensIsRefused) {
  const std::string out = (test_dir("other_reading") / "consolidation.h5").string();
  const Outcome outcome =
      run_stage(options_for(out, {kPressuresSet, "material.stiffness_reading=contact_property"}, loose_input()));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find("material.stiffness_reading = contact_property differs from " + loose_input() +
                                "'s ball_property"),
            std::string::npos)
      << outcome.errors;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ConsolidateStage, UnknownKeyIsRefused) {
  const std::string out = (test_dir("unknown_key") / "consolidation.h5").string();
  const Outcome outcome = run_stage(options_for(out, {kPressuresSet, "consolidate.pressure_kpa=[10]"}, loose_input()));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find("consolidate.pressure_kpa"), std::string::npos) << outcome.errors;
  EXPECT_FALSE(fs::exists(out));
}

TEST(ConsolidateStage, FailedRunNeverClobbersAnExistingOutput) {
  const fs::path dir = test_dir("no_clobber");
  const std::string out = (dir / "consolidation.h5").string();
  write_text(out, "an earlier result\n");
  // Bad input: refused before anything is written.
  EXPECT_EQ(run_stage(options_for(out, {"consolidate.pressures_kpa=[10, 10]"}, loose_input())).status, 2);
  // No equilibrium: in one check interval (200 steps) the servo may move a
  // wall 0.2 r_min (its cap is 1e-3 r_min per step), too little to bring it
  // to loose spheres at 10 % solids, let alone to 100 kPa on all six walls.
  const Outcome failed = run_stage(
      options_for(out, {"consolidate.pressures_kpa=[100]", "consolidate.max_steps_per_pressure=200"}, loose_input()));
  EXPECT_EQ(failed.status, 1);
  EXPECT_NE(failed.errors.find("100 kPa"), std::string::npos) << failed.errors;
  EXPECT_EQ(bytes_of(out), "an earlier result\n");
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  // A limit below one check: the steps taken (a whole check) are explained.
  const Outcome one = run_stage(
      options_for(out, {"consolidate.pressures_kpa=[100]", "consolidate.max_steps_per_pressure=1"}, loose_input()));
  EXPECT_EQ(one.status, 1);
  EXPECT_NE(one.errors.find("after 200 steps (consolidate.max_steps_per_pressure = 1, rounded up to whole checks of 200"),
            std::string::npos)
      << one.errors;
}

}  // namespace
}  // namespace triax::stage
