// Nothing a user already has is lost (issue 16): --out naming an input is
// refused by file identity in every stage, a run without --resume never
// discards an interrupted run's checkpoint (--fresh does, on purpose), and
// an unwritable output directory is refused before the first step.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/run_program.hpp"
#include "stage/consolidate_stage.hpp"
#include "stage/micro_stage.hpp"
#include "stage/pack_stage.hpp"
#include "stage/program.hpp"
#include "stage/shear_stage.hpp"
#include "stage/stage_run.hpp"
#include "stage/stop_signal.hpp"
#include "process_dir.hpp"

namespace triax::stage {
namespace {

namespace fs = std::filesystem;

// Per process, each test making its own inputs (process_dir.hpp).
const fs::path& process_dir() {
  static const testing::ProcessDir dir("output_safety_test");
  return dir.path();
}

fs::path test_dir(const std::string& name) {
  const fs::path dir = process_dir() / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

StageOptions options(const fs::path& out, std::vector<std::string> inputs, std::vector<std::string> sets = {}) {
  StageOptions o;
  o.out = out.string();
  o.inputs = std::move(inputs);
  o.sets = std::move(sets);
  o.threads = 1;
  o.quiet = true;
  o.checkpoint_seconds = -1;
  return o;
}

struct Outcome {
  int status = -1;
  std::string errors;
};

template <class Stage>
Outcome run(const char* program, Stage stage, const StageOptions& o) {
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  Outcome outcome;
  outcome.status = core::run_program(program, [&] { return stage(o); });
  outcome.errors = ::testing::internal::GetCapturedStderr();
  ::testing::internal::GetCapturedStdout();
  return outcome;
}

// A small frictionless pack at 10 kPa, made once.
const fs::path& packed() {
  static const fs::path path = [] {
    const fs::path out = test_dir("input") / "pack.h5";
    const Outcome o = run("triax-pack", run_pack_stage,
                          options(out, {}, {"specimen.coarse_count=30", "pack.unbalanced_ratio_limit=1e-3"}));
    if (o.status != 0) throw std::runtime_error("output_safety_test: the pack failed: " + o.errors);
    return out;
  }();
  return path;
}

// --out is --in, spelt the same or otherwise: exit 2, the input unchanged.
TEST(OutputSafety, OutNamingTheInputIsRefusedInEveryStageAndTheInputKept) {
  const fs::path dir = test_dir("same_file");
  const fs::path x = dir / "x.h5";
  fs::copy_file(packed(), x);
  const std::string before = bytes_of(x);
  const std::string other_spelling = (dir / "." / ".." / dir.filename() / "x.h5").string();
  for (const std::string& out : {x.string(), other_spelling}) {
    const Outcome c = run("triax-consolidate", run_consolidate_stage,
                          options(out, {x.string()}, {"consolidate.pressures_kpa=[20]"}));
    EXPECT_EQ(c.status, 2) << c.errors;
    EXPECT_NE(c.errors.find("is the input"), std::string::npos) << c.errors;
    const Outcome s = run("triax-shear", run_shear_stage, options(out, {x.string()}));
    EXPECT_EQ(s.status, 2) << s.errors;
    EXPECT_NE(s.errors.find("is the input"), std::string::npos) << s.errors;
    const Outcome m = run("triax-micro", run_micro_stage, options(out, {x.string()}));
    EXPECT_EQ(m.status, 2) << m.errors;
    EXPECT_NE(m.errors.find("is the input"), std::string::npos) << m.errors;
    EXPECT_EQ(bytes_of(x), before);
  }
}

// Interrupted, then rerun without --resume: refused naming --resume and
// --fresh, the checkpoint untouched; --fresh starts over and finishes.
TEST(OutputSafety, AForgottenResumeNeverDiscardsTheCheckpoint) {
  const fs::path dir = test_dir("forgotten_resume");
  const fs::path out = dir / "pack.h5";
  const std::vector<std::string> sets = {"specimen.coarse_count=30", "pack.unbalanced_ratio_limit=1e-3"};
  stage::request_stop();
  const Outcome stopped = run("triax-pack", run_pack_stage, options(out, {}, sets));
  stage::clear_stop_request();
  ASSERT_EQ(stopped.status, 3) << stopped.errors;
  const std::string checkpoint = io::checkpoint_path_for(out.string());
  const std::string kept = bytes_of(checkpoint);
  const Outcome again = run("triax-pack", run_pack_stage, options(out, {}, sets));
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.errors.find("--resume"), std::string::npos) << again.errors;
  EXPECT_NE(again.errors.find("--fresh"), std::string::npos) << again.errors;
  EXPECT_EQ(bytes_of(checkpoint), kept);
  StageOptions both = options(out, {}, sets);
  both.resume = both.fresh = true;
  EXPECT_EQ(run("triax-pack", run_pack_stage, both).status, 2);
  StageOptions fresh = options(out, {}, sets);
  fresh.fresh = true;
  EXPECT_EQ(run("triax-pack", run_pack_stage, fresh).status, 0);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(checkpoint));
}

// A directory nobody can write in (even root cannot create files in
// /proc): refused with exit 2 before any stepping, naming the directory.
TEST(OutputSafety, AnUnwritableOutputDirectoryIsRefusedBeforeTheFirstStep) {
  const Outcome pack = run("triax-pack", run_pack_stage, options("/proc/triax-pack.h5", {}, {"specimen.coarse_count=2000"}));
  EXPECT_EQ(pack.status, 2);
  EXPECT_NE(pack.errors.find("cannot write in the directory /proc"), std::string::npos) << pack.errors;
  const Outcome shear = run("triax-shear", run_shear_stage, options("/proc/triax-shear.h5", {packed().string()}));
  EXPECT_EQ(shear.status, 2);
  EXPECT_NE(shear.errors.find("cannot write in the directory /proc"), std::string::npos) << shear.errors;
}

}  // namespace
}  // namespace triax::stage
