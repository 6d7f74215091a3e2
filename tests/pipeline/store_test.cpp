// The store's entries (pipeline/store.hpp): a run replaces an incomplete
// one in one move.
#include <gtest/gtest.h>

#include <fstream>

#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

class StoreTest : public RunnerTest {};

TEST_F(StoreTest, AStoreEntryReplacesAnIncompleteOneInOneMove) {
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
