// Targets and the DOT graph of an expanded plan.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "pipeline/plan.hpp"
#include "plan_test_support.hpp"

namespace triax::pipeline {
namespace {

using testing::contains;
using Ids = std::vector<std::string>;

class PlanGraphTest : public testing::PlanTest {
 protected:
  Plan smoke() {
    write("base.yaml", testing::kBaseConfig);
    return load(testing::kSmokeLike);
  }
};

TEST_F(PlanGraphTest, NoTargetsMeansEveryRun) {
  const Plan plan = smoke();
  EXPECT_EQ(runs_for_targets(plan, {}).size(), plan.runs.size());
}

TEST_F(PlanGraphTest, ARunIdTargetBringsWhatItReadsTransitively) {
  EXPECT_EQ(runs_for_targets(smoke(), {"shear[f=0.2,p=100]"}),
            (Ids{"pack[f=0.2]", "consolidate[f=0.2]", "shear[f=0.2,p=100]"}));
}

// Numbers in a run id match by value, as where: does (issue 16, item 8):
// f=0 is f=0.0, p=1e2 is p=100; another value or key still is unknown.
TEST_F(PlanGraphTest, ARunIdTargetMatchesNumbersByValue) {
  const Plan plan = smoke();
  EXPECT_EQ(runs_for_targets(plan, {"shear[f=0,p=1e2]"}),
            (Ids{"pack[f=0.0]", "consolidate[f=0.0]", "shear[f=0.0,p=100]"}));
  EXPECT_EQ(runs_for_targets(plan, {"micro[f=0.00]"}).back(), "micro[f=0.0]");
  EXPECT_TRUE(contains(testing::error_of([&] { runs_for_targets(plan, {"shear[f=0.1,p=100]"}); }), "unknown target"));
  EXPECT_TRUE(contains(testing::error_of([&] { runs_for_targets(plan, {"shear[g=0,p=100]"}); }), "unknown target"));
}

TEST_F(PlanGraphTest, AStageTargetBringsAllItsRunsInPlanOrder) {
  const Plan plan = smoke();
  EXPECT_EQ(runs_for_targets(plan, {"micro[f=0.0]", "consolidate"}),
            (Ids{"pack[f=0.0]", "pack[f=0.2]", "consolidate[f=0.0]", "consolidate[f=0.2]", "shear[f=0.0,p=50]",
                 "shear[f=0.0,p=100]", "micro[f=0.0]"}));
  EXPECT_EQ(runs_for_targets(plan, {"fit"}).size(), 9u);  // 2 packs, 2 consolidations, 4 shears, fit
}

TEST_F(PlanGraphTest, UnknownTargetIsAnInputError) {
  const Plan plan = smoke();
  const std::string message = testing::error_of([&] { runs_for_targets(plan, {"shear", "sheer"}); });
  EXPECT_TRUE(contains(message, "unknown target 'sheer', expected a stage name or a run id"));
}

TEST_F(PlanGraphTest, DotHasANodePerRunInStageClustersAndAnEdgePerInput) {
  const std::string dot = plan_dot(smoke());
  EXPECT_TRUE(contains(dot, "digraph \"pipe\" {"));
  EXPECT_TRUE(contains(dot, "subgraph \"cluster_shear\" {"));
  EXPECT_TRUE(contains(dot, "\"shear[f=0.2,p=50]\" [label=\"shear[f=0.2,p=50]\\ntriax-shear\"];"));
  EXPECT_TRUE(contains(dot, "\"fit\" [label=\"fit\\ntriax-fit\"];"));
  EXPECT_TRUE(contains(dot, "\"consolidate[f=0.2]\" -> \"shear[f=0.2,p=50]\";"));
  EXPECT_TRUE(contains(dot, "\"shear[f=0.0,p=100]\" -> \"fit\";"));
  std::size_t edges = 0;
  for (auto at = dot.find(" -> "); at != std::string::npos; at = dot.find(" -> ", at + 1)) ++edges;
  EXPECT_EQ(edges, 2u + 4u + 2u * 4u + 4u);  // consolidate, shear, micro (pack+consolidate+2 shears each), fit
  EXPECT_EQ(dot.substr(dot.size() - 2), "}\n");
}

}  // namespace
}  // namespace triax::pipeline
