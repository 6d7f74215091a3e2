// Run keys (pipeline/run_key.hpp): every component counts, equal ones agree.
#include <gtest/gtest.h>

#include "core/hash.hpp"
#include "pipeline/run_key.hpp"

namespace triax::pipeline::testing {
namespace {

TEST(RunKeyTest, EveryComponentChangesTheKeyAndEqualComponentsGiveEqualKeys) {
  const RunKey base = make_run_key("p1", "a: 1\n", {{"x", "h1"}});
  EXPECT_EQ(base, make_run_key("p1", "a: 1\n", {{"x", "h1"}}));
  EXPECT_EQ(base.key.size(), 16u);
  EXPECT_EQ(base.config_hash, core::text_hash("a: 1\n"));
  for (const RunKey& other : {make_run_key("p2", "a: 1\n", {{"x", "h1"}}), make_run_key("p1", "a: 2\n", {{"x", "h1"}}),
                              make_run_key("p1", "a: 1\n", {{"x", "h2"}}), make_run_key("p1", "a: 1\n", {{"y", "h1"}}),
                              make_run_key("p1", "a: 1\n", {}),
                              make_run_key("p1", "a: 1\n", {{"x", "h1"}, {"x", "h1"}})})
    EXPECT_NE(other.key, base.key);
}

}  // namespace
}  // namespace triax::pipeline::testing
