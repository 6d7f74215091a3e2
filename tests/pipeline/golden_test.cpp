// `triax check` and `triax bless` against a golden file (issue 5, "Golden
// regression").
#include <gtest/gtest.h>

#include <sstream>

#include "pipeline/commands.hpp"
#include "pipeline/golden.hpp"
#include "pipeline/golden_file.hpp"
#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

class GoldenTest : public RunnerTest {
 protected:
  void SetUp() override {
    RunnerTest::SetUp();
    // shear: its value within 0.5; its series within 1 % (the largest
    // element, 3 value, sets the difference).
    plan_.checks["shear"] = {{"value", {0.5, 0.0}}, {"/series", {0.0, 0.01}}};
    plan_.checks["fit"] = {{"/series@scale", {1e-9, 0.0}}};
    plan_.checks["pack"] = {{"value", {0.0, 0.0}}};
    plan_.checks["consolidate"] = {{"value", {0.0, 0.0}}};
    plan_.checks["other"] = {{"value", {0.0, 0.0}}};
  }
  Workspace workspace() const { return {store_root(), lookup()}; }
  int check(std::string& text) {
    std::ostringstream out;
    const int code = check_pipeline(plan_, workspace(), out);
    text = out.str();
    return code;
  }
  std::string bless(const Ids& targets = {}) {
    std::ostringstream out;
    EXPECT_EQ(bless_pipeline(plan_, workspace(), targets, out), 0);
    return out.str();
  }
};

TEST_F(GoldenTest, BlessWritesEveryRunsHashAndQuantitiesAndCheckFindsThemIdentical) {
  run();
  const std::string blessed = bless();
  EXPECT_TRUE(contains(blessed, "blessed 6 run(s) into " + plan_.golden_file)) << blessed;
  EXPECT_TRUE(contains(blessed, "shear[p=100]: new (output " + lock().runs.at("shear[p=100]").output + ")"));
  const GoldenFile golden = read_golden_file(plan_.golden_file);
  ASSERT_EQ(golden.runs.size(), 6u);
  EXPECT_EQ(golden.runs.at("shear[p=100]").quantities.at("value"), std::vector<double>{6.0});
  EXPECT_EQ(golden.runs.at("shear[p=100]").quantities.at("/series"), (std::vector<double>{6, 12, 18}));
  EXPECT_EQ(golden.runs.at("fit").quantities.at("/series@scale"), std::vector<double>{18.0});

  std::string table;
  EXPECT_EQ(check(table), 0) << table;
  EXPECT_TRUE(contains(table, "shear[p=100] | (output hash) |")) << table;
  EXPECT_TRUE(contains(table, "identical")) << table;
  EXPECT_TRUE(contains(table, "6 identical, 0 within tolerance, 0 failed, 0 missing: check passed")) << table;
}

TEST_F(GoldenTest, ADifferentOutputWithinTolerancePasses) {
  plan_.checks["fit"] = {{"/series@scale", {0.1, 0.0}}};
  run();
  bless();
  set_config("shear[p=200]", testing::fake_config(4.01));  // value 7 -> 7.01, series 21 -> 21.03
  run();
  std::string table;
  EXPECT_EQ(check(table), 0) << table;
  EXPECT_TRUE(contains(table, "run          | quantity      | golden | got   | difference | tolerance | ok\n")) << table;
  EXPECT_TRUE(contains(table, "shear[p=200] | value         | 7      | 7.01  | 0.01       | 0.5       | ok\n")) << table;
  EXPECT_TRUE(contains(table, "shear[p=200] | /series[2]    | 21     | 21.03 | 0.03       | 0.21      | ok\n")) << table;
  EXPECT_TRUE(contains(table, "fit          | /series@scale | 18     | 18.01 | 0.01       | 0.1       | ok\n")) << table;
  EXPECT_TRUE(contains(table, "4 identical, 2 within tolerance, 0 failed, 0 missing: check passed")) << table;
}

TEST_F(GoldenTest, AQuantityOutsideItsToleranceFailsWithTheTable) {
  run();
  bless();
  set_config("shear[p=200]", testing::fake_config(5));  // value 7 -> 8
  run();
  std::string table;
  EXPECT_EQ(check(table), 1);
  EXPECT_TRUE(contains(table, "shear[p=200] | value         | 7      | 8   | 1          | 0.5       | FAIL")) << table;
  EXPECT_TRUE(contains(table, "shear[p=200] | /series[2]    | 21     | 24  | 3          | 0.21      | FAIL")) << table;
  // fit moved too (its scale is 19): exact tolerance, so it fails as well.
  EXPECT_TRUE(contains(table, "fit          | /series@scale | 18     | 19  | 1          | 1e-09     | FAIL")) << table;
  EXPECT_TRUE(contains(table, "REGRESSION")) << table;
}

TEST_F(GoldenTest, AMissingRunFailsTheCheck) {
  run();
  bless();
  fs::remove_all(store().entry_dir(key_of("other")));
  std::string table;
  EXPECT_EQ(check(table), 1);
  EXPECT_TRUE(contains(table, "other        | (output)")) << table;
  EXPECT_TRUE(contains(table, "missing")) << table;
  EXPECT_TRUE(contains(table, "other: no fresh output: missing: not in the store")) << table;
}

TEST_F(GoldenTest, ARunWithoutAGoldenEntryOrAGoldenRunWithoutAPlanRunFails) {
  run();
  bless({"pack"});
  std::string table;
  EXPECT_EQ(check(table), 1);
  EXPECT_TRUE(contains(table, "other: not in the golden file (bless it: triax bless")) << table;
  GoldenFile golden = read_golden_file(plan_.golden_file);
  golden.runs["gone"] = {"0123", {}};
  write_golden_file(plan_.golden_file, golden);
  bless();
  golden = read_golden_file(plan_.golden_file);
  EXPECT_EQ(golden.runs.count("gone"), 0u);  // a whole bless drops it
}

TEST_F(GoldenTest, AChangedOutputWithNothingToCompareFails) {
  plan_.checks.erase("other");
  run();
  bless();
  set_config("other", testing::fake_config(6.5));
  run();
  std::string table;
  EXPECT_EQ(check(table), 1);
  EXPECT_TRUE(contains(table, "stage other has no quantities to compare")) << table;
}

TEST_F(GoldenTest, AQuantityTheNewOutputLacksFailsItsRow) {
  run();
  bless();
  set_config("shear[p=100]", testing::fake_config(3, "  omit_series: true\n"));
  run(1, {"shear[p=100]"});
  std::string table;
  EXPECT_EQ(check(table), 1);
  EXPECT_TRUE(contains(table, "shear[p=100] | /series       | 3 values | (unreadable) |")) << table;
  EXPECT_TRUE(contains(table, "quantity /series: /series is missing")) << table;
}

TEST_F(GoldenTest, BlessOfTargetsUpdatesOnlyThemAndSaysWhatMoved) {
  run();
  bless();
  const std::string before = lock().runs.at("shear[p=100]").output;
  set_config("shear[p=100]", testing::fake_config(3.5));
  set_config("other", testing::fake_config(9));
  run();
  const std::string changes = bless({"shear[p=100]"});
  EXPECT_TRUE(contains(changes, "blessed 1 run(s)")) << changes;
  EXPECT_TRUE(contains(changes, "shear[p=100]: output " + before + " -> " + lock().runs.at("shear[p=100]").output))
      << changes;
  EXPECT_TRUE(contains(changes, "    value: 6 -> 6.5")) << changes;
  EXPECT_TRUE(contains(changes, "    /series: 3 values, largest change at [2]: 18 -> 19.5")) << changes;
  const GoldenFile golden = read_golden_file(plan_.golden_file);
  EXPECT_EQ(golden.runs.at("other").quantities.at("value"), std::vector<double>{6.0});  // kept
  EXPECT_EQ(golden.runs.at("shear[p=100]").quantities.at("value"), std::vector<double>{6.5});
  EXPECT_TRUE(contains(bless({"shear[p=100]"}), "1 run(s) unchanged"));
}

TEST_F(GoldenTest, BlessRefusesRunsThatAreNotFreshAndWritesNothing) {
  run();
  set_config("other", testing::fake_config(9));
  std::ostringstream out;
  try {
    bless_pipeline(plan_, workspace(), {}, out);
    FAIL() << "blessed a stale run";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "other: stale: config changed (fake.value: 6 -> 9)")) << e.what();
  }
  EXPECT_FALSE(fs::exists(plan_.golden_file));
}

TEST_F(GoldenTest, GoldenFilesRoundTripNumbersExactly) {
  GoldenFile golden;
  golden.runs["a"] = {"00112233", {{"x", {0.1}}, {"/y", {1e-300, -2.5, 1.0 / 3.0}}, {"/e", {}}}};
  write_golden_file(plan_.golden_file, golden);
  const GoldenFile back = read_golden_file(plan_.golden_file);
  EXPECT_EQ(back.runs.at("a"), golden.runs.at("a"));
  EXPECT_TRUE(contains(testing::read_text(plan_.golden_file), "x: 0.1\n"));
  EXPECT_EQ(number_text(std::numeric_limits<double>::infinity()), ".inf");
}

TEST_F(GoldenTest, AMalformedGoldenFileIsNamedWithItsLine) {
  fs::create_directories(dir_ / "golden");
  std::ofstream(plan_.golden_file) << "runs:\n  a:\n    output: \"1\"\n    quantities: {x: abc}\n";
  const std::string message = io::testing::error_of([&] { read_golden_file(plan_.golden_file); });
  EXPECT_EQ(message, plan_.golden_file + ":4:21: runs.a.quantities.x must be a number, not abc");
}

}  // namespace
}  // namespace triax::pipeline::testing
