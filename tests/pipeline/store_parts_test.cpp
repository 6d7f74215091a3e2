// The runner's small parts: run keys, the lock file's format, program
// lookup, the store's entries.
#include <gtest/gtest.h>

#include <fstream>

#include "pipeline/run_key.hpp"
#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

TEST(RunKeyTest, EveryComponentChangesTheKeyAndEqualComponentsGiveEqualKeys) {
  const RunKey base = make_run_key("p1", "a: 1\n", {{"x", "h1"}});
  EXPECT_EQ(base, make_run_key("p1", "a: 1\n", {{"x", "h1"}}));
  EXPECT_EQ(base.key.size(), 16u);
  EXPECT_EQ(base.config_hash, text_hash("a: 1\n"));
  for (const RunKey& other : {make_run_key("p2", "a: 1\n", {{"x", "h1"}}), make_run_key("p1", "a: 2\n", {{"x", "h1"}}),
                              make_run_key("p1", "a: 1\n", {{"x", "h2"}}), make_run_key("p1", "a: 1\n", {{"y", "h1"}}),
                              make_run_key("p1", "a: 1\n", {}),
                              make_run_key("p1", "a: 1\n", {{"x", "h1"}, {"x", "h1"}})})
    EXPECT_NE(other.key, base.key);
}

class LockFileTest : public RunnerTest {};

TEST_F(LockFileTest, RoundTripsAndAnAbsentFileIsEmpty) {
  EXPECT_TRUE(read_lock_file(file("none.lock")).runs.empty());
  LockFile l;
  l.runs["b[f=0.2,p=100]"] = {"k1", "triax-shear", "0000000000001234", "c1", {{"a", "0e12"}}, "o1"};
  l.runs["a"] = {"k2", "triax-pack", "p2", "c2", {}, "o2"};
  write_lock_file(file("x.lock"), l);
  EXPECT_EQ(read_lock_file(file("x.lock")), l);
  const std::string text = testing::read_text(file("x.lock"));
  EXPECT_TRUE(contains(text, "program_hash: \"0000000000001234\"")) << text;  // a string to every YAML reader
  EXPECT_EQ(lock_path_for(plan_), file("chain.lock"));
}

TEST_F(LockFileTest, AMalformedLockFileIsNamedWithItsLineAndColumn) {
  std::ofstream(file("bad.lock")) << "runs:\n  a:\n    key: k\n    program: p\n    kee: x\n";
  EXPECT_EQ(io::testing::error_of([&] { read_lock_file(file("bad.lock")); }),
            file("bad.lock") + ":5:5: unknown key 'kee' (expected one of: key, program, program_hash, config_hash, "
                               "inputs, output)");
  std::ofstream(file("short.lock")) << "runs:\n  a:\n    key: k\n";
  EXPECT_EQ(io::testing::error_of([&] { read_lock_file(file("short.lock")); }),
            file("short.lock") + ":2:3: runs.a.config_hash is missing");
}

TEST_F(LockFileTest, ProgramsAreFoundBesideTheRunnerFirstAndNotFoundNamesWhereItLooked) {
  // The test binary and triax-fake-stage are both in the build's bin/.
  const ProgramLookup beside = ProgramLookup::beside_executable_then_path();
  EXPECT_EQ(beside.find("triax-fake-stage"), fs::path(TRIAX_FAKE_STAGE).lexically_normal().string());
  EXPECT_EQ(lookup().find("triax-fake-stage"), (dir_ / "bin" / "triax-fake-stage").string());
  const ProgramLookup two({file("a"), file("b")});
  EXPECT_EQ(io::testing::error_of([&] { two.find("triax-shear"); }),
            "program triax-shear not found (looked in " + file("a") + ", " + file("b") +
                "); build it, or install every program into one bin/ with cmake --install");
}

TEST_F(LockFileTest, AStoreEntryReplacesAnIncompleteOneInOneMove) {
  const Store s = store();
  const std::string first = s.make_run_dir("k");
  std::ofstream(first + "/out.h5") << "one";
  s.commit_run(first, "k", "h1");
  EXPECT_EQ(*s.recorded_output_hash("k"), "h1");
  const std::string second = s.make_run_dir("k");
  std::ofstream(second + "/out.h5") << "two";
  s.commit_run(second, "k", "h2");
  EXPECT_EQ(testing::read_text(s.output_path("k")), "two");
  EXPECT_EQ(dir_entries("runs"), Ids{"k"});
  EXPECT_EQ(dir_entries("tmp"), Ids{});
}

}  // namespace
}  // namespace triax::pipeline::testing
