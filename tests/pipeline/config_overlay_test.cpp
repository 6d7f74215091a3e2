// Layering a run's configuration: merge of mappings, dotted overrides.
#include "pipeline/config_overlay.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "pipeline/canonical_yaml.hpp"

namespace triax::pipeline {
namespace {

std::string text(const YAML::Node& node) { return canonical_yaml(node); }

TEST(Merged, MergesMappingsRecursivelyAndReplacesEverythingElse) {
  const YAML::Node base = YAML::Load("a: {x: 1, y: {p: 1, q: 2}}\nb: [1, 2]\nc: 3\nd: {k: 1}\n");
  const YAML::Node over = YAML::Load("a: {y: {q: 20, r: 30}}\nb: [9]\nd: 4\ne: new\n");
  EXPECT_EQ(text(merged(base, over)), "a:\n  x: 1\n  y:\n    p: 1\n    q: 20\n    r: 30\nb: [9]\nc: 3\nd: 4\ne: new\n");
  // Neither argument changes (yaml-cpp nodes are references).
  EXPECT_EQ(text(base), "a:\n  x: 1\n  y:\n    p: 1\n    q: 2\nb: [1, 2]\nc: 3\nd:\n  k: 1\n");
  EXPECT_EQ(text(over), "a:\n  y:\n    q: 20\n    r: 30\nb: [9]\nd: 4\ne: new\n");
}

TEST(WithValueAt, SetsADottedPathCreatingOrReplacingSections) {
  const YAML::Node config = YAML::Load("shear: {p: 1, q: 2}\nflat: 5\n");
  EXPECT_EQ(text(with_value_at(config, {"shear", "p"}, YAML::Node("100"))), "flat: 5\nshear:\n  p: 100\n  q: 2\n");
  EXPECT_EQ(text(with_value_at(config, {"new", "deep", "k"}, YAML::Load("[1, 2]"))),
            "flat: 5\nnew:\n  deep:\n    k: [1, 2]\nshear:\n  p: 1\n  q: 2\n");
  // A value where the path needs a section gives way, as with --set.
  EXPECT_EQ(text(with_value_at(config, {"flat", "k"}, YAML::Node("1"))), "flat:\n  k: 1\nshear:\n  p: 1\n  q: 2\n");
  EXPECT_EQ(text(with_value_at(config, {"shear"}, YAML::Node("off"))), "flat: 5\nshear: off\n");
  EXPECT_EQ(text(config), "flat: 5\nshear:\n  p: 1\n  q: 2\n");
}

}  // namespace
}  // namespace triax::pipeline
