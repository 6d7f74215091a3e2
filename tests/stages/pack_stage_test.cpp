// triax-pack: the void ratio of a frictionless monodisperse packing, the
// achieved fines content, overlaps in the packed state, an imported
// specimen, resume and thread independence byte for byte, and bad input.
#include "core/run_program.hpp"
#include "stage/pack_stage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "dem/system.hpp"
#include "io/hdf5.hpp"
#include "io/sphere_csv.hpp"
#include "io/state_file.hpp"
#include "io/text_file.hpp"
#include "io/xdmf_check.hpp"
#include "protocols/specimen.hpp"
#include "stage/checkpoint_file.hpp"
#include "stage/program.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"

namespace triax::stage {
namespace {

namespace fs = std::filesystem;

fs::path test_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "pack_stage_test" / name;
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

StageOptions options_for(const std::string& out, std::vector<std::string> sets) {
  StageOptions o;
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
  std::string output;  // stdout
};

// As the executable would: through run_program's exit status contract.
Outcome run_stage(const StageOptions& options) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  Outcome outcome;
  outcome.status = core::run_program("triax-pack", [&] { return run_pack_stage(options); });
  outcome.errors = ::testing::internal::GetCapturedStderr();
  outcome.output = ::testing::internal::GetCapturedStdout();
  return outcome;
}

io::hdf5::Id open_file(const std::string& path) {
  return io::hdf5::Id(io::hdf5::check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path), H5Fclose);
}
double root_double(const std::string& path, const std::string& name) {
  return io::hdf5::read_double_attribute(open_file(path).get(), name);
}
std::uint64_t root_count(const std::string& path, const std::string& name) {
  return io::hdf5::read_uint64_attribute(open_file(path).get(), name);
}
std::string root_string(const std::string& path, const std::string& name) {
  return io::hdf5::read_string_attribute(open_file(path).get(), name);
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// The binary specimen most tests look at: f_c = 0.15 at R = 4 with 10
// coarse spheres, so N_f = 0.15 / 0.85 * 10 * 64 = 112.9 is not an integer.
// Packed to an unbalanced ratio of 1e-3 rather than 1e-4 to keep the tests
// fast (the 1e-4 default is exercised by the void ratio test).
constexpr double kFines = 0.15;
constexpr int kCoarse = 10;
const std::vector<std::string> kBinarySets = {
    "specimen.fines_content=0.15", "specimen.coarse_count=10", "specimen.seed=7",
    "pack.unbalanced_ratio_limit=1e-3"};

// The uninterrupted one-thread run that the others are compared with.
const std::string& reference_run() {
  static const std::string path = [] {
    // One folder per process: ctest runs each test in its own process, and
    // two of them building the reference side by side must not share it.
    const std::string out = (test_dir("reference_" + std::to_string(getpid())) / "pack.h5").string();
    const Outcome outcome = run_stage(options_for(out, kBinarySets));
    if (outcome.status != 0) throw std::runtime_error("pack_stage_test: reference run failed: " + outcome.errors);
    return out;
  }();
  return path;
}

// Exit 0 and the documented attributes, consistent with the state itself.
TEST(PackStage, WritesThePackedStateWithItsSummary) {
  const std::string& out = reference_run();
  EXPECT_TRUE(fs::exists(io::run_record_path_for(out)));
  EXPECT_FALSE(fs::exists(io::checkpoint_path_for(out)));
  const io::StateLabel label = io::read_state_label(out);
  EXPECT_EQ(label.stage, "pack");
  EXPECT_EQ(label.confining_pressure, 10e3);
  EXPECT_EQ(root_string(out, "specimen_source"), "random");

  const dem::SystemState state = io::read_state(out);
  EXPECT_EQ(state.material.friction, 0.0);  // pack.friction's default: the study packs frictionless
  // e = (V - V_s) / V_s (PHYSICS.md), recomputed from the stored spheres and walls.
  double solid = 0.0, d_max = 0.0;
  for (const double r : state.particles.radius) {
    solid += sphere_volume(r);
    d_max = std::max(d_max, 2 * r);
  }
  EXPECT_DOUBLE_EQ(root_double(out, "void_ratio"), (state.walls.volume() - solid) / solid);
  EXPECT_DOUBLE_EQ(root_double(out, "cell_size_over_d_max"), std::cbrt(state.walls.volume()) / d_max);
  // Equilibrium as configured: the ratio below 1e-3, every wall within 0.5 % of 10 kPa.
  EXPECT_LT(root_double(out, "unbalanced_ratio"), 1e-3);
  for (int w = 0; w < dem::kWallCount; ++w) EXPECT_NEAR(state.walls.stress(w), 10e3, 0.005 * 10e3) << "wall " << w;
  EXPECT_NEAR(root_double(out, "mean_wall_stress"), 10e3, 0.005 * 10e3);
  EXPECT_EQ(root_string(out, "stopped_by"), "unbalanced_ratio");

  // The convergence trace: every check of both stages, the last one the state written.
  const core::Table trace = io::read_table(out, "/convergence");
  ASSERT_EQ(trace.columns, (std::vector<std::string>{"step", "stage", "unbalanced_ratio", "void_ratio",
                                                      "mean_wall_stress", "worst_wall_error"}));
  ASSERT_FALSE(trace.rows.empty());
  const std::vector<double>& last = trace.rows.back();
  EXPECT_EQ(last[0], static_cast<double>(root_count(out, "pack_steps")));
  EXPECT_EQ(last[1], 1.0);
  EXPECT_EQ(last[2], root_double(out, "unbalanced_ratio"));
  EXPECT_EQ(last[3], root_double(out, "void_ratio"));
  std::uint64_t precompression_rows = 0;
  for (std::size_t k = 0; k < trace.rows.size(); ++k) {
    EXPECT_EQ(trace.rows[k][0], 200.0 * static_cast<double>(k + 1)) << "a check every 200 steps, row " << k;
    precompression_rows += trace.rows[k][1] == 0.0;
  }
  EXPECT_EQ(200 * precompression_rows, root_count(out, "precompression_steps"));
}

// The settled-void-ratio rule (pack.settle_window_steps): with a ratio limit
// of 1e-5 that takes 55,600 steps, e holds within 1e-3 over 2000 steps long
// before. The stop must be where the rule says: the walls within tolerance,
// the ratio below 10x its limit but not below it, and e within the change
// over the whole window, which lies in the final stage.
TEST(PackStage, SettledVoidRatioRuleStopsWhereTheVoidRatioHolds) {
  const fs::path dir = test_dir("settled");
  const std::string out = (dir / "pack.h5").string();
  std::vector<std::string> sets = kBinarySets;
  sets.back() = "pack.unbalanced_ratio_limit=1e-5";
  sets.push_back("pack.settle_window_steps=2000");
  sets.push_back("pack.settle_void_ratio_change=1e-3");
  const Outcome outcome = run_stage(options_for(out, sets));
  ASSERT_EQ(outcome.status, 0) << outcome.errors;
  EXPECT_NE(outcome.output.find("stopped_by: settled_void_ratio"), std::string::npos) << outcome.output;
  EXPECT_EQ(root_string(out, "stopped_by"), "settled_void_ratio");
  const double ratio = root_double(out, "unbalanced_ratio");
  EXPECT_GE(ratio, 1e-5);
  EXPECT_LT(ratio, 1e-4);

  const core::Table trace = io::read_table(out, "/convergence");
  const double end = trace.rows.back()[0];
  EXPECT_EQ(end, static_cast<double>(root_count(out, "pack_steps")));
  double lo = INFINITY, hi = -INFINITY;
  int in_window = 0;
  for (const std::vector<double>& row : trace.rows) {
    if (row[0] + 2000 < end) continue;
    EXPECT_EQ(row[1], 1.0) << "the window lies in the final stage";
    lo = std::min(lo, row[3]);
    hi = std::max(hi, row[3]);
    ++in_window;
  }
  EXPECT_EQ(in_window, 11);  // steps end - 2000 .. end
  EXPECT_LT(hi - lo, 1e-3);
  EXPECT_LT(trace.rows.back()[5], 0.005);
  // It stopped at the first check where the rule held: at the check before, it did not.
  const double first_final = static_cast<double>(root_count(out, "precompression_steps")) + 200.0;
  const std::vector<double>& before = trace.rows[trace.rows.size() - 2];
  double lo_before = INFINITY, hi_before = -INFINITY;
  for (const std::vector<double>& row : trace.rows)
    if (row[0] <= before[0] && row[0] + 2000 >= before[0]) {
      lo_before = std::min(lo_before, row[3]);
      hi_before = std::max(hi_before, row[3]);
    }
  const bool held_before = first_final + 2000 <= before[0] && before[2] < 1e-4 && before[5] < 0.005 &&
                           hi_before - lo_before < 1e-3;
  EXPECT_FALSE(held_before);

  // Resumed after every chunk, it stops at the very same step with the same bytes:
  // the window's history travels in the checkpoint.
  const std::string resumed = (dir / "resumed.h5").string();
  StageOptions o = options_for(resumed, sets);
  o.checkpoint_seconds = 0;
  int pieces = 0;
  for (Outcome piece;; ++pieces) {
    stage::request_stop();
    piece = run_stage(o);
    stage::clear_stop_request();
    if (piece.status == 0) break;
    ASSERT_EQ(piece.status, 3) << piece.errors;
    o.resume = true;
    ASSERT_LT(pieces, 100);
  }
  EXPECT_GT(pieces, 3);
  EXPECT_TRUE(bytes_of(resumed) == bytes_of(out)) << "resumed artifact differs from the uninterrupted one";
}

// 1e8 spheres need ~190 GiB: refused at once (exit 2) with the need and
// what the machine has, before anything is placed or written.
TEST(PackStage, ASpecimenTooLargeForThisMachineIsRefusedBeforePlacing) {
  const std::optional<double> available = stage::available_memory_bytes();
  if (!available || *available > protocols::pack_memory_estimate(100000000))
    GTEST_SKIP() << "this machine could hold 1e8 spheres";
  const fs::path dir = test_dir("too_large");
  const std::string out = (dir / "pack.h5").string();
  const auto started = std::chrono::steady_clock::now();
  const Outcome outcome = run_stage(options_for(out, {"specimen.coarse_count=100000000"}));
  EXPECT_EQ(outcome.status, 2);
  for (const char* part : {"100000000 coarse + 0 fine particles need about 191 GiB to pack", "GiB available",
                           "/proc/meminfo MemAvailable", "specimen.coarse_count"})
    EXPECT_NE(outcome.errors.find(part), std::string::npos) << part << "\n" << outcome.errors;
  EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5)) << "refused before placing";
  EXPECT_TRUE(fs::is_empty(dir));
}

// SIGINT while 70,000 spheres are placed: exit 3 with a message, nothing
// written (the placement has no checkpoint: a rerun places them again).
TEST(PackStage, AStopWhilePlacingExitsThreeAndWritesNothing) {
  const fs::path dir = test_dir("stop_placing");
  const std::string out = (dir / "pack.h5").string();
  stage::request_stop();
  const Outcome outcome = run_stage(options_for(out, {"specimen.coarse_count=70000"}));
  stage::clear_stop_request();
  EXPECT_EQ(outcome.status, 3) << outcome.errors;
  EXPECT_NE(outcome.errors.find("stopped while placing the spheres (65536 of 70000 placed); nothing was written"),
            std::string::npos)
      << outcome.errors;
  EXPECT_TRUE(fs::is_empty(dir));
}

// The rule's keys: a window that is not a whole number of checks, a change
// outside (0, 0.1), and a change without a window are refused (exit 2).
TEST(PackStage, SettledVoidRatioKeysAreCheckedWithTheirRanges) {
  const fs::path dir = test_dir("settled_keys");
  const std::string out = (dir / "pack.h5").string();
  const Outcome odd = run_stage(options_for(out, {"pack.settle_window_steps=1500"}));
  EXPECT_EQ(odd.status, 2);
  EXPECT_NE(odd.errors.find("pack.settle_window_steps = 1500 is not a multiple of the 200"), std::string::npos)
      << odd.errors;
  const Outcome big = run_stage(options_for(out, {"pack.settle_window_steps=2000", "pack.settle_void_ratio_change=0.5"}));
  EXPECT_EQ(big.status, 2);
  EXPECT_NE(big.errors.find("pack.settle_void_ratio_change"), std::string::npos) << big.errors;
  const Outcome alone = run_stage(options_for(out, {"pack.settle_void_ratio_change=1e-4"}));
  EXPECT_EQ(alone.status, 2);
  EXPECT_NE(alone.errors.find("only used with pack.settle_window_steps > 0"), std::string::npos) << alone.errors;
  EXPECT_FALSE(fs::exists(out));
}

// Beside the artifact, its ParaView view (io/state_xdmf.hpp): the particles
// and the stored contacts of "/", every reference resolving to a dataset of
// the declared shape and type.
TEST(PackStage, WritesAnXdmfViewOfTheStateBesideIt) {
  const std::string& out = reference_run();
  const fs::path xdmf = io::sibling_path(out, ".xdmf");
  ASSERT_TRUE(fs::exists(xdmf));
  const std::string text = bytes_of(xdmf.string());
  EXPECT_NE(text.find("<Grid Name=\"root\""), std::string::npos) << text;
  EXPECT_NE(text.find("pack.h5:/particles/velocity"), std::string::npos) << text;
  if (!io::read_state(out).history_pairs.empty()) {
    EXPECT_NE(text.find("<Grid Name=\"root contacts\""), std::string::npos) << text;
    EXPECT_NE(text.find("pack.h5:/contacts/shear_force"), std::string::npos) << text;
  }
  const std::vector<std::string> problems = io::testing::xdmf_problems(xdmf);
  EXPECT_TRUE(problems.empty()) << io::testing::xdmf_problem_text(problems);
}

// The achieved fines content equals the target within one fine particle:
// the stored count N_f gives a fraction no farther from the target than
// N_f - 1 or N_f + 1 would (f = V_f / (V_f + V_c), PHYSICS.md).
TEST(PackStage, AchievedFinesContentIsTheTargetWithinOneFineParticle) {
  const std::string& out = reference_run();
  const dem::SystemState state = io::read_state(out);
  std::int64_t coarse = 0, fine = 0;
  double v_coarse = 0.0, v_fine = 0.0, v_one_fine = 0.0;
  for (std::size_t p = 0; p < state.particles.size(); ++p) {
    const double v = sphere_volume(state.particles.radius[p]);
    if (state.particles.fraction[p] == dem::Fraction::fine) {
      ++fine;
      v_fine += v;
      v_one_fine = v;
    } else {
      ++coarse;
      v_coarse += v;
    }
  }
  ASSERT_EQ(coarse, kCoarse);
  ASSERT_GT(fine, 1);
  const double achieved = v_fine / (v_fine + v_coarse);
  const auto fraction_with = [&](double fines_volume) { return fines_volume / (fines_volume + v_coarse); };
  const double error = std::abs(achieved - kFines);
  EXPECT_LE(error, std::abs(fraction_with(v_fine - v_one_fine) - kFines));
  EXPECT_LE(error, std::abs(fraction_with(v_fine + v_one_fine) - kFines));
  EXPECT_GT(error, 0.0);  // 112.9 fines cannot be exact: the count was rounded, not the fraction faked
  EXPECT_DOUBLE_EQ(root_double(out, "fines_content"), achieved);
  EXPECT_EQ(root_double(out, "fines_content_target"), kFines);
  EXPECT_EQ(root_count(out, "coarse_count"), static_cast<std::uint64_t>(coarse));
  EXPECT_EQ(root_count(out, "fine_count"), static_cast<std::uint64_t>(fine));
  EXPECT_EQ(fine, 113);  // round(0.15 / 0.85 * 10 * 4^3) = round(112.94)
}

// No overlap above 2 % of the fine radius in the packed state, ball-ball by
// brute force over all pairs and ball-wall. Expected ~0.2 %: a coarse-coarse
// contact carries <f> = pi d_c^2 p / (Z phi) = 4e-4 N at 10 kPa (Z ~ 6,
// phi ~ 0.6); on a coarse-fine contact (kn = k0 r_c r_f / (r_c + r_f) =
// 8.6e3 N/m) that is 4.7e-8 m = 0.17 % of r_f, and the largest forces of a
// jammed packing are a few times the mean (exponential tail: Mueth, Jaeger
// & Nagel, PRE 57, 3164 (1998)).
TEST(PackStage, NoOverlapAboveTwoPercentOfTheFineRadius) {
  const dem::SystemState state = io::read_state(reference_run());
  const auto& ps = state.particles;
  const double r_fine = *std::min_element(ps.radius.begin(), ps.radius.end());
  double worst = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    for (std::size_t j = i + 1; j < ps.size(); ++j)
      worst = std::max(worst, ps.radius[i] + ps.radius[j] - (ps.position[j] - ps.position[i]).norm());
    for (int a = 0; a < 3; ++a) {
      worst = std::max(worst, ps.radius[i] - (ps.position[i][a] - state.walls.position[2 * a]));
      worst = std::max(worst, ps.radius[i] - (state.walls.position[2 * a + 1] - ps.position[i][a]));
    }
  }
  EXPECT_GT(worst, 0.0);  // packed at 10 kPa: something touches
  EXPECT_LT(worst, 0.02 * r_fine);
}

// Resume equals uninterrupted, byte for byte: stopped (as SIGINT would)
// after the first chunk of steps, resumed and stopped again, resumed to the
// end, with a checkpoint after every chunk.
TEST(PackStage, ResumedRunEqualsUninterruptedByteForByte) {
  const fs::path dir = test_dir("resume");
  const std::string out = (dir / "pack.h5").string();
  StageOptions o = options_for(out, kBinarySets);
  o.checkpoint_seconds = 0;
  stage::request_stop();
  const Outcome first = run_stage(o);
  stage::clear_stop_request();
  ASSERT_EQ(first.status, 3) << first.errors;
  EXPECT_NE(first.errors.find(io::checkpoint_path_for(out)), std::string::npos) << first.errors;  // stderr, as every stage
  ASSERT_TRUE(fs::exists(io::checkpoint_path_for(out)));
  EXPECT_FALSE(fs::exists(out));

  o.resume = true;
  stage::request_stop();
  const Outcome second = run_stage(o);
  stage::clear_stop_request();
  ASSERT_EQ(second.status, 3) << second.errors;

  const Outcome last = run_stage(o);
  ASSERT_EQ(last.status, 0) << last.errors;
  EXPECT_FALSE(fs::exists(io::checkpoint_path_for(out)));
  EXPECT_TRUE(bytes_of(out) == bytes_of(reference_run())) << "resumed artifact differs from the uninterrupted one";
}

// A resume refuses a checkpoint made with other parameters (exit 2).
TEST(PackStage, ResumeRefusesACheckpointOfOtherParameters) {
  const fs::path dir = test_dir("resume_other");
  const std::string out = (dir / "pack.h5").string();
  StageOptions o = options_for(out, kBinarySets);
  stage::request_stop();
  const Outcome first = run_stage(o);
  stage::clear_stop_request();
  ASSERT_EQ(first.status, 3) << first.errors;
  o.sets.push_back("pack.pressure_kpa=20");
  o.resume = true;
  const Outcome other = run_stage(o);
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.errors.find(io::checkpoint_path_for(out)), std::string::npos) << other.errors;
}

// 1 thread equals 2 threads, byte for byte (ARCHITECTURE.md: accumulation
// in a fixed order). A short run (loose equilibrium: a few thousand steps,
// with contacts, neighbour rebuilds and moving walls) because two threads
// on a shared or single core are slow.
TEST(PackStage, TwoThreadsEqualOneThreadByteForByte) {
  const dem::ScopedParallelMinimum threaded(0);  // the specimen is small
  const fs::path dir = test_dir("threads");
  std::vector<std::string> sets = kBinarySets;
  sets.back() = "pack.unbalanced_ratio_limit=0.3";
  sets.push_back("pack.stress_tolerance=0.2");
  StageOptions one = options_for((dir / "one.h5").string(), sets);
  StageOptions two = options_for((dir / "two.h5").string(), sets);
  two.threads = 2;
  const Outcome first = run_stage(one);
  ASSERT_EQ(first.status, 0) << first.errors;
  const Outcome second = run_stage(two);
  stage::use_threads(1);
  ASSERT_EQ(second.status, 0) << second.errors;
  EXPECT_GT(root_count(one.out, "pack_steps"), 2000u);  // more than one chunk of steps
  EXPECT_TRUE(bytes_of(one.out) == bytes_of(two.out)) << "2-thread artifact differs from the 1-thread one";
}

// An equilibrated specimen imported from a CSV (as another code would hand
// it over) at the same pressure and friction barely changes: the walls start
// at the spheres' bounding box, i.e. out by the ball-wall overlaps (< 2 % of
// r_f, above), so they move back in by about that and the void ratio
// changes by about (1 + e) 6 * 0.02 r_f / L, below 1e-3.
TEST(PackStage, ImportedEquilibratedSpecimenBarelyChanges) {
  const fs::path dir = test_dir("import");
  const std::string csv = (dir / "spheres.csv").string();
  const dem::SystemState packed = io::read_state(reference_run());
  io::write_sphere_csv(csv, packed.particles);
  const std::string out = (dir / "pack.h5").string();
  const Outcome outcome =
      run_stage(options_for(out, {"specimen.import_csv=" + csv, "pack.unbalanced_ratio_limit=1e-3"}));
  ASSERT_EQ(outcome.status, 0) << outcome.errors;
  EXPECT_EQ(root_string(out, "specimen_source"), "import");
  const double e_before = root_double(reference_run(), "void_ratio");
  EXPECT_NEAR(root_double(out, "void_ratio"), e_before, 1e-3);
  EXPECT_EQ(root_count(out, "fine_count"), root_count(reference_run(), "fine_count"));
  EXPECT_DOUBLE_EQ(root_double(out, "fines_content"), root_double(reference_run(), "fines_content"));
  std::printf("imported: e %.6f -> %.6f in %llu steps (packing took %llu)\n", e_before, root_double(out, "void_ratio"),
              static_cast<unsigned long long>(root_count(out, "pack_steps")),
              static_cast<unsigned long long>(root_count(reference_run(), "pack_steps")));
  // It starts in equilibrium but for the walls: far fewer steps than packing took.
  EXPECT_LT(root_count(out, "pack_steps"), root_count(reference_run(), "pack_steps") / 2);
}

std::vector<std::int32_t> import_rows(const std::string& path) {
  const io::hdf5::Id file = open_file(path);
  const io::hdf5::Id set(io::hdf5::check(H5Dopen2(file.get(), "/particles/import_row", H5P_DEFAULT), "open"),
                         H5Dclose);
  std::vector<std::int32_t> rows(io::hdf5::dataset_shape(set.get()).at(0));
  io::hdf5::read_all(set.get(), H5T_NATIVE_INT32, rows.data());
  return rows;
}

// An imported specimen is stepped in Z-order, whatever the file's order (a
// file's own order made two threads slower than one), and the user's
// numbering survives as /particles/import_row: particle k is file row
// import_row[k]. The same spheres in reversed rows pack to the same bits.
TEST(PackStage, AnImportIsSteppedInSpaceOrderAndKeepsItsFileRows) {
  const fs::path dir = test_dir("import_order");
  dem::ParticleSet spheres = io::read_state(reference_run()).particles;
  const std::string csv = (dir / "spheres.csv").string(), reversed_csv = (dir / "reversed.csv").string();
  io::write_sphere_csv(csv, spheres);
  dem::ParticleSet reversed;
  for (std::size_t k = spheres.size(); k-- > 0;) reversed.add(spheres.position[k], spheres.radius[k], spheres.fraction[k]);
  io::write_sphere_csv(reversed_csv, reversed);
  const std::vector<std::string> loose = {"pack.unbalanced_ratio_limit=1e-2", "pack.precompression_factor=1"};
  const std::string out = (dir / "pack.h5").string(), reversed_out = (dir / "reversed.h5").string();
  std::vector<std::string> sets = loose, reversed_sets = loose;
  sets.push_back("specimen.import_csv=" + csv);
  reversed_sets.push_back("specimen.import_csv=" + reversed_csv);
  ASSERT_EQ(run_stage(options_for(out, sets)).status, 0);
  ASSERT_EQ(run_stage(options_for(reversed_out, reversed_sets)).status, 0);

  const dem::ParticleSet file = io::read_sphere_csv(csv);
  const dem::SystemState state = io::read_state(out);
  const std::vector<std::int32_t> rows = import_rows(out);
  ASSERT_EQ(rows.size(), file.size());
  std::vector<std::int32_t> sorted = rows;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], static_cast<std::int32_t>(k)) << "a permutation";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(state.particles.radius[k], file.radius[rows[k]]) << k;
    EXPECT_EQ(state.particles.fraction[k], file.fraction[rows[k]]) << k;
  }
  // Space order: the file's order is not it (the reference was packed and moved since it was ordered).
  EXPECT_NE(rows, sorted);

  const dem::SystemState other = io::read_state(reversed_out);
  EXPECT_TRUE(other.particles.position == state.particles.position) << "the reversed file packs to other bits";
  EXPECT_TRUE(other.walls.position == state.walls.position);
  const std::vector<std::int32_t> reversed_rows = import_rows(reversed_out);
  for (std::size_t k = 0; k < rows.size(); ++k)
    EXPECT_EQ(reversed_rows[k], static_cast<std::int32_t>(rows.size()) - 1 - rows[k]) << k;
}

// The band of void ratios for frictionless equal spheres packed in a walled
// cube, as a function of N (a wall-layer correction of the bulk value):
// the bulk random close packing solid fraction phi_b of frictionless spheres
// (0.64, e = 0.56) lies in [0.634, 0.66] (0.634: Song, Wang & Makse, Nature 453, 629 (2008);
// up to 0.66 for slow compressions: Chaudhuri, Berthier & Sastry, PRL 104,
// 165701 (2010); O'Hern et al., PRE 68, 011306 (2003) find 0.64). Within one
// radius of a flat wall only the spheres touching it put solid, a
// hemisphere each: a monolayer covering the wall's area fraction c gives a
// layer solid fraction phi_w = 2/3 c, c between random sequential adsorption
// (0.547, Feder, J. Theor. Biol. 87, 237 (1980)) and the hexagonal layer
// (0.907), so phi_w in [0.365, 0.605]. With the density a product of the
// three axes' wall profiles, the mean over a cube of side L is
//   phi(L) = phi_b (1 - (1 - phi_w / phi_b) d / L)^3,  L / d = (N pi / (6 phi))^(1/3),
// solved for phi at given N: e in [0.587, 0.973] at N = 200 (L / d = 5.8,
// where the wall layers hold 40 % of the volume). (Check: at the study's N = 14169, L / d = 23,
// the band is e in [0.53, 0.67] and the study's Table 3 gives 0.639.)
struct VoidRatioBand {
  double low, high;
};
VoidRatioBand wall_corrected_band(double n) {
  const auto solid_fraction = [n](double phi_b, double phi_w) {
    double phi = phi_b;
    for (int k = 0; k < 100; ++k) {  // a contraction: converges in a few steps
      const double side_over_d = std::cbrt(n * std::numbers::pi / (6.0 * phi));
      phi = phi_b * std::pow(1.0 - (1.0 - phi_w / phi_b) / side_over_d, 3);
    }
    return phi;
  };
  const double densest = solid_fraction(0.66, 2.0 / 3.0 * 0.907);
  const double loosest = solid_fraction(0.634, 2.0 / 3.0 * 0.547);
  return {1.0 / densest - 1.0, 1.0 / loosest - 1.0};
}

TEST(PackStage, FrictionlessMonodisperseVoidRatioInTheWallCorrectedBand) {
  constexpr int n = 200;
  const VoidRatioBand band = wall_corrected_band(n);
  const VoidRatioBand study = wall_corrected_band(14169);
  EXPECT_TRUE(0.639 > study.low && 0.639 < study.high) << study.low << " " << study.high;

  // The defaults (f_c = 0, mu = 0, 10 kPa, unbalanced ratio 1e-4). Seed 2
  // packs in ~7e4 steps; other seeds took up to 3.6e5 (frictionless
  // packings rearrange in bursts before they settle).
  const std::string out = (test_dir("void_ratio") / "pack.h5").string();
  const Outcome outcome = run_stage(options_for(out, {"specimen.coarse_count=200", "specimen.seed=2"}));
  ASSERT_EQ(outcome.status, 0) << outcome.errors;
  EXPECT_LT(root_double(out, "unbalanced_ratio"), 1e-4);
  EXPECT_EQ(root_double(out, "fines_content"), 0.0);
  const double e = root_double(out, "void_ratio");
  EXPECT_GT(e, band.low);
  EXPECT_LT(e, band.high);
  std::printf("void ratio %.4f at N = %d, L / d_max = %.3f; band [%.3f, %.3f]; %.0f steps\n", e, n,
              root_double(out, "cell_size_over_d_max"), band.low, band.high, static_cast<double>(root_count(out, "pack_steps")));
}

// Bad input: exit 2 with the key (or file) in the message.
TEST(PackStage, UnknownKeyIsRefusedByName) {
  const std::string out = (test_dir("unknown_key") / "pack.h5").string();
  const Outcome outcome = run_stage(options_for(out, {"pack.presure_kpa=20"}));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find("pack.presure_kpa"), std::string::npos) << outcome.errors;
}

TEST(PackStage, FinesContentOfOneIsRefusedWithItsRange) {
  const std::string out = (test_dir("fines_one") / "pack.h5").string();
  const Outcome outcome = run_stage(options_for(out, {"specimen.fines_content=1"}));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find("specimen.fines_content"), std::string::npos) << outcome.errors;
  EXPECT_NE(outcome.errors.find("[0, 1)"), std::string::npos) << outcome.errors;
}

// Three spheres, the last two overlapping by 10 % of the smaller radius
// (the tolerance is 1 %); touching spheres (0 and 1) are fine.
std::string overlapping_csv(const fs::path& dir) {
  const std::string csv = (dir / "overlapping.csv").string();
  write_text(csv,
             "x,y,z,r\n"
             "0,0,0,1e-4\n"
             "2e-4,0,0,1e-4\n"
             "2e-4,1.9e-4,0,1e-4\n");
  return csv;
}

TEST(PackStage, OverlappingCsvIsRefusedNamingTheFileAndTheSpheres) {
  const fs::path dir = test_dir("overlapping_csv");
  const std::string csv = overlapping_csv(dir);
  const Outcome outcome = run_stage(options_for((dir / "pack.h5").string(), {"specimen.import_csv=" + csv}));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find(csv), std::string::npos) << outcome.errors;
  EXPECT_NE(outcome.errors.find("particles 1 and 2"), std::string::npos) << outcome.errors;
}

// An all-fines import has no coarse grain: refused at import (issue 16, 6).
TEST(PackStage, AnAllFinesImportIsRefusedNamingTheFile) {
  const fs::path dir = test_dir("all_fines");
  const std::string csv = (dir / "fines.csv").string();
  write_text(csv, "x,y,z,r,fraction\n0,0,0,1e-4,1\n3e-4,0,0,1e-4,1\n");
  const Outcome outcome = run_stage(options_for((dir / "pack.h5").string(), {"specimen.import_csv=" + csv}));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find(csv), std::string::npos) << outcome.errors;
  EXPECT_NE(outcome.errors.find("[0, 1)"), std::string::npos) << outcome.errors;
  EXPECT_FALSE(fs::exists(dir / "pack.h5"));
}

TEST(PackStage, PlacementKeysConflictWithAnImport) {
  const fs::path dir = test_dir("import_conflict");
  const std::string csv = (dir / "one.csv").string();
  write_text(csv, "x,y,z,r\n0,0,0,1e-4\n");
  const Outcome outcome = run_stage(
      options_for((dir / "pack.h5").string(), {"specimen.import_csv=" + csv, "specimen.fines_content=0.1"}));
  EXPECT_EQ(outcome.status, 2);
  EXPECT_NE(outcome.errors.find("specimen.fines_content"), std::string::npos) << outcome.errors;
}

// A failed run leaves an existing output untouched, whatever the failure:
// bad input (exit 2) or no equilibrium within pack.max_steps (exit 1).
TEST(PackStage, FailedRunsLeaveAnExistingOutputUntouched) {
  const fs::path dir = test_dir("untouched");
  const std::string out = (dir / "pack.h5").string();
  const std::string precious = "an earlier result, not to be clobbered\n";
  write_text(out, precious);
  const std::string csv = overlapping_csv(dir);

  EXPECT_EQ(run_stage(options_for(out, {"pack.presure_kpa=20"})).status, 2);
  EXPECT_EQ(run_stage(options_for(out, {"specimen.fines_content=1"})).status, 2);
  EXPECT_EQ(run_stage(options_for(out, {"specimen.import_csv=" + csv})).status, 2);
  const Outcome stuck = run_stage(options_for(out, {"specimen.coarse_count=20", "pack.max_steps=400"}));
  EXPECT_EQ(stuck.status, 1);
  EXPECT_NE(stuck.errors.find("pack.max_steps"), std::string::npos) << stuck.errors;

  EXPECT_EQ(bytes_of(out), precious);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"overlapping.csv", "pack.h5"}));  // no temporaries, no record
}

}  // namespace
}  // namespace triax::stage
