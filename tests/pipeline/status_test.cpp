// `triax status`: fresh, or why not (the reasons `ninja -d explain` would give).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pipeline/commands.hpp"
#include "pipeline/config_diff.hpp"
#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

class StatusTest : public RunnerTest {};

TEST_F(StatusTest, NeverRunIsMissingAndReadersWaitForTheirInputs) {
  EXPECT_EQ(status_of("pack"), "missing");
  EXPECT_EQ(status_of("consolidate"), "waits for pack");
  EXPECT_EQ(status_of("fit"), "waits for shear[p=100], shear[p=200]");
}

TEST_F(StatusTest, AChangedParameterIsNamedWithItsOldAndNewValue) {
  run();
  set_config("shear[p=100]", "fake:\n  value: 3\n  comment: new\n");
  set_config("consolidate", "fake:\n  value: 2.5\n");
  EXPECT_EQ(status_of("consolidate"), "stale: config changed (fake.value: 2 -> 2.5)");
  // Its reader's own change is known before its input has rerun.
  EXPECT_EQ(status_of("shear[p=100]"), "waits for consolidate; config changed (fake.comment: (none) -> new)");
}

TEST_F(StatusTest, AnInputWithANewOutputIsNamed) {
  run();
  set_config("consolidate", testing::fake_config(2.5));
  run(1, {"pack", "consolidate"});
  EXPECT_EQ(status_of("consolidate"), "fresh");
  EXPECT_EQ(status_of("shear[p=100]"), "stale: input consolidate changed");
  EXPECT_EQ(status_of("fit"), "waits for shear[p=100], shear[p=200]");
  EXPECT_EQ(status_of("other"), "fresh");
}

TEST_F(StatusTest, AChangedProgramIsNamed) {
  run();
  std::ofstream(dir_ / "bin" / "triax-fake-stage", std::ios::app | std::ios::binary) << '\0';  // a rebuild
  EXPECT_EQ(status_of("pack"), "stale: program triax-fake-stage changed");
  EXPECT_EQ(status_of("other"), "stale: program triax-fake-stage changed");
  // Every run reruns (new keys), and each gives the bytes it gave before.
  const ExecutionSummary rerun = run();
  EXPECT_EQ(rerun.count(Outcome::ran), 6u) << log_;
  EXPECT_EQ(status_of("fit"), "fresh");
}

// A fresh clone: the committed lock file was written by another store and
// build. Its runs are new here, not "stale: program changed"; that the
// pipeline file changed a run's configuration since the lock is still said
// (which keys, only a store that ran the old one can tell).
TEST_F(StatusTest, ALockFileFromAnotherStoreSaysNewNotProgramChanged) {
  run();
  fs::remove_all(store_root());
  std::ofstream(dir_ / "bin" / "triax-fake-stage", std::ios::app | std::ios::binary) << '\0';  // another build
  EXPECT_EQ(status_of("pack"), "missing: new in this store");
  EXPECT_EQ(status_of("consolidate"), "waits for pack");
  set_config("consolidate", "fake:\n  value: 2.5\n");
  EXPECT_EQ(status_of("consolidate"), "waits for pack; config changed");
  run(1, {"pack"});
  EXPECT_EQ(status_of("consolidate"), "missing: new in this store; config changed");
}

// A report reads every shear: its reasons name three runs of a list and
// count the rest; `status -v` names them all.
TEST_F(StatusTest, LongListsOfInputsAreShortenedAndNamedInFullOnRequest) {
  EXPECT_EQ(listed({"a", "b", "c"}, 3), "a, b, c");
  EXPECT_EQ(listed({"a", "b", "c", "d", "e"}, 3), "a, b, c and 2 more");
  EXPECT_EQ(listed({}, 3), "");
  for (const char* id : {"shear[p=300]", "shear[p=400]", "shear[p=500]"}) add(id, "shear", 3, {"consolidate"});
  const Ids shears = {"shear[p=100]", "shear[p=200]", "shear[p=300]", "shear[p=400]", "shear[p=500]"};
  add("report", "report", 7, shears);
  EXPECT_EQ(status_of("report"), "waits for shear[p=100], shear[p=200], shear[p=300] and 2 more");
  run();
  set_config("consolidate", testing::fake_config(2.5));
  run(1, {"pack", "consolidate", "shear"});
  EXPECT_EQ(status_of("report"), "stale: 5 inputs changed: shear[p=100], shear[p=200], shear[p=300] and 2 more");
  std::ostringstream out;
  EXPECT_EQ(show_status(plan_, Workspace{store_root(), lookup()}, out, nullptr, /*in_full=*/true), 0);
  EXPECT_TRUE(contains(out.str(), "stale: 5 inputs changed: shear[p=100], shear[p=200], shear[p=300], shear[p=400], "
                                  "shear[p=500]\n"))
      << out.str();
}

TEST_F(StatusTest, ConfigChangesFlattenNestedKeysAndCompareListsByText) {
  EXPECT_EQ(config_changes("a: {b: 1, c: [1, 2]}\nd: x\n", "a: {b: 2, c: [1, 3]}\ne: y\n"),
            (Ids{"a.b: 1 -> 2", "a.c: [1, 2] -> [1, 3]", "d: x -> (none)", "e: (none) -> y"}));
  EXPECT_EQ(config_changes("a: 1\n", "a: 1\n"), Ids{});
  EXPECT_EQ(config_changes("a: [\n", "a: 1\n"), Ids{});  // not YAML: nothing to say by key
}

TEST_F(StatusTest, TheCommandPrintsOneAlignedLinePerRunAndACount) {
  run(1, {"pack"});
  std::ostringstream out;
  EXPECT_EQ(show_status(plan_, Workspace{store_root(), lookup()}, out), 0);
  const std::string text = out.str();
  EXPECT_TRUE(contains(text, "pack          fresh\n")) << text;
  EXPECT_TRUE(contains(text, "consolidate   missing\n")) << text;
  EXPECT_TRUE(contains(text, "1 of 6 runs fresh (store " + store_root())) << text;
}

}  // namespace
}  // namespace triax::pipeline::testing
