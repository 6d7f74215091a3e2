// The lock file's format (pipeline/lock_file.hpp): round trip, errors with
// line and column.
#include <gtest/gtest.h>

#include <fstream>

#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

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

}  // namespace
}  // namespace triax::pipeline::testing
