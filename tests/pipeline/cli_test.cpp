// The `triax` executable end to end on a pipeline file of fake stages:
// exit statuses, where the store and the lock file go, what each command
// prints.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "../io/test_support.hpp"
#include "runner_test_support.hpp"

#ifndef TRIAX_RUNNER
#error "TRIAX_RUNNER (the path of triax) must be defined by tests/CMakeLists.txt"
#endif

namespace triax::pipeline::testing {
namespace {

// a, then b at two values reading a; b's value is checked within 0.5.
const char* const kPipeline = R"(description: the runner's CLI test
stages:
  a:
    program: triax-fake-stage
    config: {fake: {value: 1}}
  b:
    program: triax-fake-stage
    foreach: {v: [2, 3]}
    inputs: [a]
    set: {fake.value: "${v}"}
check:
  b:
    value: {absolute: 0.5}
golden: golden
)";

class CliTest : public io::testing::FreshDirTest {
 protected:
  void SetUp() override {
    FreshDirTest::SetUp();
    write(kPipeline);
  }
  void write(const std::string& text) { std::ofstream(file("pipe.yaml")) << text; }
  // Runs `triax ARGS` in the test's directory; its exit status, with
  // stdout in out_ and stderr in err_.
  int triax(const std::string& args, const std::string& environment = "env -u TRIAX_STORE") {
    const std::string command = "cd '" + dir_.string() + "' && " + environment + " '" + TRIAX_RUNNER + "' " + args +
                                " > out.txt 2> err.txt";
    const int status = std::system(command.c_str());
    out_ = read_text(file("out.txt"));
    err_ = read_text(file("err.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string out_, err_;
};

TEST_F(CliTest, RunUsesDotTriaxInTheCurrentDirectoryAndWritesTheLockBesideTheFile) {
  EXPECT_EQ(triax("run pipe.yaml"), 0) << err_;
  EXPECT_TRUE(contains(err_, "[1/3] run a (triax-fake-stage): missing\n")) << err_;
  EXPECT_TRUE(contains(err_, "3 ran, 0 fresh, 0 failed, 0 blocked\n")) << err_;
  EXPECT_TRUE(fs::exists(dir_ / ".triax" / "by-name" / "pipe" / "b[v=3]" / "out.h5"));
  EXPECT_TRUE(fs::exists(dir_ / "pipe.lock"));
  EXPECT_EQ(triax("run pipe.yaml -j 2"), 0) << err_;
  EXPECT_TRUE(contains(err_, "0 ran, 3 fresh")) << err_;
}

TEST_F(CliTest, TheStoreComesFromTriaxStoreOrDashDashStore) {
  EXPECT_EQ(triax("run pipe.yaml", "TRIAX_STORE=" + file("env-store")), 0) << err_;
  EXPECT_TRUE(fs::is_directory(file("env-store/runs")));
  EXPECT_EQ(triax("run pipe.yaml b[v=2] --store option-store"), 0) << err_;
  EXPECT_TRUE(contains(err_, "2 ran, 0 fresh")) << err_;  // a and b[v=2] only
  EXPECT_TRUE(fs::is_directory(file("option-store/runs")));
  EXPECT_FALSE(fs::exists(dir_ / ".triax"));
}

TEST_F(CliTest, StatusSaysWhatChanged) {
  EXPECT_EQ(triax("run pipe.yaml"), 0) << err_;
  std::string text = kPipeline;
  text.replace(text.find("value: 1"), 8, "value: 1.5");
  write(text);
  EXPECT_EQ(triax("status pipe.yaml"), 0) << err_;
  EXPECT_TRUE(contains(out_, "a       stale: config changed (fake.value: 1 -> 1.5)\n")) << out_;
  EXPECT_TRUE(contains(out_, "b[v=2]  waits for a\n")) << out_;
  EXPECT_TRUE(contains(out_, "0 of 3 runs fresh")) << out_;
}

TEST_F(CliTest, BlessThenCheckPassesAndARegressionExitsOne) {
  EXPECT_EQ(triax("run pipe.yaml"), 0) << err_;
  EXPECT_EQ(triax("check pipe.yaml"), 1) << out_;  // nothing blessed yet
  EXPECT_EQ(triax("bless pipe.yaml"), 0) << err_;
  EXPECT_TRUE(contains(out_, "blessed 3 run(s) into golden/pipe.yaml\n")) << out_;
  EXPECT_TRUE(fs::exists(file("golden/pipe.yaml")));
  EXPECT_EQ(triax("check pipe.yaml"), 0) << out_;
  EXPECT_TRUE(contains(out_, "3 identical, 0 within tolerance, 0 failed, 0 missing: check passed")) << out_;

  std::string text = kPipeline;
  text.replace(text.find("value: 1"), 8, "value: 2");  // b moves by 1, beyond 0.5
  write(text);
  EXPECT_EQ(triax("run pipe.yaml"), 0) << err_;
  EXPECT_EQ(triax("check pipe.yaml"), 1) << out_;
  EXPECT_TRUE(contains(out_, "b[v=2] | value         | 3      | 4   | 1          | 0.5       | FAIL\n")) << out_;
}

TEST_F(CliTest, AFailedRunExitsOneAndNamesItsLog) {
  std::string text = kPipeline;
  text.replace(text.find("value: 1"), 8, "value: 1, fail: true");
  write(text);
  EXPECT_EQ(triax("run pipe.yaml"), 1);
  EXPECT_TRUE(contains(err_, "0 ran, 0 fresh, 1 failed, 2 blocked\n  failed: a (exit 2), log: ")) << err_;
  EXPECT_TRUE(contains(err_, "/failed/")) << err_;
}

TEST_F(CliTest, BadInputExitsTwoWithTheFileLineAndColumn) {
  write("stages:\n  a: {program: triax-fake-stage, inptus: []}\n");
  EXPECT_EQ(triax("run pipe.yaml"), 2);
  EXPECT_TRUE(contains(err_, "triax: error: pipe.yaml:2:34: unknown key 'inptus'")) << err_;
  EXPECT_EQ(triax("run nothing.yaml"), 2);
  EXPECT_EQ(triax("run pipe.yaml -j 0"), 2);  // CLI11's range
  EXPECT_EQ(triax("frobnicate pipe.yaml"), 2);
}

TEST_F(CliTest, AProgramThatIsNowhereIsBadInputNamingWhereTriaxLooked) {
  write("stages:\n  a: {program: triax-nowhere}\n");
  EXPECT_EQ(triax("run pipe.yaml"), 2);
  EXPECT_TRUE(contains(err_, "program triax-nowhere not found (looked in " +
                                 fs::path(TRIAX_RUNNER).parent_path().string()))
      << err_;
}

TEST_F(CliTest, GraphPrintsDot) {
  EXPECT_EQ(triax("graph pipe.yaml"), 0) << err_;
  EXPECT_TRUE(contains(out_, "digraph")) << out_;
  EXPECT_TRUE(contains(out_, "b[v=3]")) << out_;
}

}  // namespace
}  // namespace triax::pipeline::testing
