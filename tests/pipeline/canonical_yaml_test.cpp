// The canonical config text: one spelling per configuration, readable back.
#include "pipeline/canonical_yaml.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <string>

#include "../io/test_support.hpp"
#include "io/config.hpp"

namespace triax::pipeline {
namespace {

TEST(CanonicalYaml, SortsKeysInBlockMapsAndWritesListsInFlow) {
  const YAML::Node config = YAML::Load(R"(
shear: {rate: 40, confining_pressure_kpa: 100, strains: [0.05, 0.2]}
material:
  friction: 0.5
  damping: 0.7
empty: {}
nothing: ~
nested: [[1, 2], {b: 1, a: 2}]
)");
  EXPECT_EQ(canonical_yaml(config),
            "empty: {}\n"
            "material:\n  damping: 0.7\n  friction: 0.5\n"
            "nested: [[1, 2], {a: 2, b: 1}]\n"
            "nothing: ~\n"
            "shear:\n  confining_pressure_kpa: 100\n  rate: 40\n  strains: [0.05, 0.2]\n");
  EXPECT_EQ(canonical_yaml(YAML::Node()), "{}\n");
  EXPECT_EQ(canonical_yaml(YAML::Load("{}")), "{}\n");
}

TEST(CanonicalYaml, KeepsScalarsAsWrittenAndQuotesOnlyWhatYamlWouldMisread) {
  const YAML::Node config = YAML::Load(R"(
a: 0.20
b: 1.0e+7
c: "100"
d: "~"
e: ""
f: "a: b"
g: " lead"
h: "#x"
i: true
j: "null"
k: "x, y"
l: triax-shear
)");
  EXPECT_EQ(canonical_yaml(config),
            "a: 0.20\nb: 1.0e+7\nc: 100\nd: \"~\"\ne: \"\"\nf: \"a: b\"\ng: \" lead\"\nh: \"#x\"\ni: true\n"
            "j: \"null\"\nk: x, y\nl: triax-shear\n");
}

TEST(CanonicalYaml, ParsesBackToTheSameTree) {
  const std::string text = "a: {x: [\"\", \"~\", \"a, b\", \"[x\", -1, 0.20]}\nb: \"multi\\nline\"\nc: ~\n";
  const YAML::Node config = YAML::Load(text);
  const std::string canonical = canonical_yaml(config);
  const YAML::Node back = YAML::Load(canonical);
  EXPECT_EQ(canonical_yaml(back), canonical);
  const YAML::Node list = back["a"]["x"];
  ASSERT_EQ(list.size(), 6u);
  EXPECT_EQ(list[0].Scalar(), "");
  EXPECT_TRUE(list[0].IsScalar());
  EXPECT_EQ(list[1].Scalar(), "~");
  EXPECT_TRUE(list[1].IsScalar());
  EXPECT_EQ(list[2].Scalar(), "a, b");
  EXPECT_EQ(list[3].Scalar(), "[x");
  EXPECT_EQ(list[5].Scalar(), "0.20");
  EXPECT_EQ(back["b"].Scalar(), "multi\nline");
  EXPECT_TRUE(back["c"].IsNull());
}

class CanonicalYamlFileTest : public io::testing::FreshDirTest {};

TEST_F(CanonicalYamlFileTest, TheProgramsConfigReadsIt) {
  const YAML::Node config = YAML::Load(
      "shear: {confining_pressure_kpa: 100, state_strains: [0.05, 0.2]}\n"
      "specimen: {seed: 7, label: \"a: b\"}\n");
  const std::string path = file("config.yaml");
  std::ofstream(path) << canonical_yaml(config);
  io::Config read = io::Config::from_file(path);
  const io::Range any{0, 1e9};
  EXPECT_EQ(read.get_double("shear.confining_pressure_kpa", 0, any), 100.0);
  EXPECT_EQ(read.get_double_list("shear.state_strains", {}, any, true), (std::vector<double>{0.05, 0.2}));
  EXPECT_EQ(read.get_int("specimen.seed", 0, any), 7);
  EXPECT_EQ(read.get_string("specimen.label", ""), "a: b");
}

}  // namespace
}  // namespace triax::pipeline
