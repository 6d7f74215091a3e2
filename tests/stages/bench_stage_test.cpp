// triax-bench (lib/stage/bench_stage): the same state on 1 and 2 threads
// in every case, an import in any row order steps to the same state, the
// independent copies beside a run, and bad options.
#include "stage/bench_stage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/input_error.hpp"
#include "dem/system.hpp"

namespace triax::stage {
namespace {

namespace fs = std::filesystem;

// stdout of one run, CaptureStdout as the tests of the other stages.
std::string bench_output(const BenchOptions& o) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  try {
    EXPECT_EQ(run_bench_stage(o), 0);
  } catch (...) {
    ::testing::internal::GetCapturedStderr();
    ::testing::internal::GetCapturedStdout();
    throw;
  }
  ::testing::internal::GetCapturedStderr();
  return ::testing::internal::GetCapturedStdout();
}

std::string value_of(const std::string& output, const std::string& key) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key + ": ", 0) == 0) return line.substr(key.size() + 2);
  return "";
}

BenchOptions small_case() {
  BenchOptions o;
  o.particles = 300;
  o.steps = 300;
  o.threads = 1;
  return o;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / "bench_stage_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(BenchStage, TwoThreadsStepToTheSameStateAsOne) {
  const dem::ScopedParallelMinimum threaded(0);  // the case is small
  BenchOptions o = small_case();
  o.case_name = "binary";
  const std::string one = bench_output(o);
  o.threads = 2;
  const std::string two = bench_output(o);
  ASSERT_FALSE(value_of(one, "state_hash").empty()) << one;
  EXPECT_EQ(value_of(one, "state_hash"), value_of(two, "state_hash"));
  EXPECT_EQ(value_of(two, "threads"), "2");
  EXPECT_FALSE(value_of(one, "particle_steps_per_second").empty());
}

// Imports are renumbered along the Z-order curve with ties by position: the
// same spheres in another row order step to the same state; in the file's
// order (--keep-file-order) they do not.
TEST(BenchStage, AnImportInAnyRowOrderStepsToTheSameState) {
  const fs::path dir = fresh_dir("import_order");
  BenchOptions o = small_case();
  o.export_csv = (dir / "spheres.csv").string();
  const std::string packed = bench_output(o);
  std::ifstream in(*o.export_csv);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> rows;
  for (std::string line; std::getline(in, line);) rows.push_back(line);
  ASSERT_GT(rows.size(), 100u);
  std::shuffle(rows.begin(), rows.end(), std::mt19937_64(7));
  std::ofstream shuffled(dir / "shuffled.csv");
  shuffled << header << "\n";
  for (const std::string& row : rows) shuffled << row << "\n";
  shuffled.close();

  BenchOptions imported = small_case();
  imported.box = value_of(packed, "box");
  imported.import_csv = *o.export_csv;
  const std::string a = bench_output(imported);
  imported.import_csv = (dir / "shuffled.csv").string();
  const std::string b = bench_output(imported);
  EXPECT_EQ(value_of(a, "case"), "import");
  EXPECT_EQ(value_of(a, "state_hash"), value_of(b, "state_hash"));
  imported.keep_file_order = true;
  const std::string c = bench_output(imported);
  EXPECT_NE(value_of(c, "state_hash"), value_of(b, "state_hash"));
}

// The pack's creep and the drained shear: deterministic as the static
// cases, on the workload they name.
TEST(BenchStage, ThePackAndShearCasesStepToTheSameStateOnTwoThreads) {
  const dem::ScopedParallelMinimum threaded(0);  // the cases are small
  for (const std::string name : {"pack", "shear"}) {
    BenchOptions o = small_case();
    o.case_name = name;
    const std::string one = bench_output(o);
    o.threads = 2;
    const std::string two = bench_output(o);
    ASSERT_FALSE(value_of(one, "state_hash").empty()) << one;
    EXPECT_EQ(value_of(one, "state_hash"), value_of(two, "state_hash")) << name;
    EXPECT_EQ(value_of(one, "case"), name);
    EXPECT_EQ(value_of(one, "mixture"), "binary");
    EXPECT_EQ(value_of(one, "friction"), name == "pack" ? "0" : "0.5");
    if (name == "shear") {
      EXPECT_EQ(value_of(one, "strain_rate_per_s"), "1") << "Table 4 at 100 kPa";
    }
  }
}

// The ceiling beside the run: as many one-thread copies as threads, timed
// after the run, which they leave as it was.
TEST(BenchStage, IndependentCopiesAreTimedAfterTheRunAndLeaveItAlone) {
  const dem::ScopedParallelMinimum threaded(0);
  for (const std::string name : {"binary", "shear"}) {
    BenchOptions o = small_case();
    o.case_name = name;
    o.threads = 2;
    const std::string plain = bench_output(o);
    o.against_independent_copies = true;
    const std::string with = bench_output(o);
    EXPECT_EQ(value_of(with, "state_hash"), value_of(plain, "state_hash")) << name;
    EXPECT_EQ(value_of(plain, "independent_copies"), "") << "only when asked";
    EXPECT_EQ(value_of(with, "independent_copies"), "2");
    const double copies = std::stod(value_of(with, "independent_copies_particle_steps_per_second"));
    const double run = std::stod(value_of(with, "particle_steps_per_second"));
    EXPECT_GT(copies, 0.0);
    EXPECT_TRUE(std::isfinite(copies));
    EXPECT_NEAR(std::stod(value_of(with, "threads_over_independent_copies")), run / copies, 1e-3 * run / copies + 5e-4);
  }
}

TEST(BenchStage, AShearShorterThanTheTimedStepsIsRefused) {
  BenchOptions o = small_case();
  o.case_name = "shear";
  o.strain_rate_per_s = 1e5;  // 20 % in under 100 steps
  try {
    bench_output(o);
    ADD_FAILURE() << "a shear shorter than --steps was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is more than the shear"), std::string::npos) << e.what();
  }
}

TEST(BenchStage, AnImportNeedsASixNumberBox) {
  const fs::path dir = fresh_dir("bad_box");
  std::ofstream(dir / "s.csv") << "x,y,z,r\n0.5,0.5,0.5,0.1\n";
  BenchOptions o = small_case();
  o.import_csv = (dir / "s.csv").string();
  try {
    bench_output(o);
    ADD_FAILURE() << "an import without --box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--import-csv needs --box"), std::string::npos) << e.what();
  }
  o.box = "0,1,0,1,0";
  try {
    bench_output(o);
    ADD_FAILURE() << "a five-number box was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be six numbers"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace triax::stage
