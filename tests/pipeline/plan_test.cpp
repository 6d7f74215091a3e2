// Expansion of pipeline files into runs: matrix, order, inputs, configs.
#include "pipeline/plan.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "pipeline/scalar_number.hpp"
#include "plan_test_support.hpp"

namespace triax::pipeline {
namespace {

using testing::kBaseConfig;
using testing::kSmokeLike;
using Ids = std::vector<std::string>;

Ids ids_of(const Plan& plan) {
  Ids ids;
  for (const auto& run : plan.runs) ids.push_back(run.id);
  return ids;
}

class PlanExpansionTest : public testing::PlanTest {
 protected:
  Plan smoke() {
    write("base.yaml", kBaseConfig);
    return load(kSmokeLike);
  }
};

TEST_F(PlanExpansionTest, SmokeLikeFileExpandsToOneRunPerMatrixPointInStageOrder) {
  const Plan plan = smoke();
  EXPECT_EQ(ids_of(plan), (Ids{"pack[f=0.0]", "pack[f=0.2]", "consolidate[f=0.0]", "consolidate[f=0.2]",
                               "shear[f=0.0,p=50]", "shear[f=0.0,p=100]", "shear[f=0.2,p=50]", "shear[f=0.2,p=100]",
                               "micro[f=0.0]", "micro[f=0.2]", "fit"}));
  const PlannedRun& shear = plan.run("shear[f=0.2,p=50]");
  EXPECT_EQ(shear.stage, "shear");
  EXPECT_EQ(shear.program, "triax-shear");
  EXPECT_EQ(shear.matrix, (std::map<std::string, std::string>{{"f", "0.2"}, {"p", "50"}}));
  EXPECT_EQ(shear.where.str(), file("pipe.yaml") + ":18:3");
  EXPECT_EQ(plan.run("fit").matrix.size(), 0u);
  EXPECT_THROW(plan.run("shear[f=0.5,p=50]"), std::out_of_range);
}

TEST_F(PlanExpansionTest, InputsFanOutByTheVariablesTheStagesShare) {
  const Plan plan = smoke();
  EXPECT_EQ(plan.run("pack[f=0.0]").inputs, Ids{});
  EXPECT_EQ(plan.run("consolidate[f=0.2]").inputs, Ids{"pack[f=0.2]"});
  // One consolidation per f feeds one shear per (f, p).
  EXPECT_EQ(plan.run("shear[f=0.2,p=100]").inputs, Ids{"consolidate[f=0.2]"});
  EXPECT_EQ(plan.run("shear[f=0.0,p=50]").inputs, Ids{"consolidate[f=0.0]"});
  // Entries in the order written, each stage's runs in matrix order.
  EXPECT_EQ(plan.run("micro[f=0.0]").inputs,
            (Ids{"pack[f=0.0]", "consolidate[f=0.0]", "shear[f=0.0,p=50]", "shear[f=0.0,p=100]"}));
  // A stage without foreach shares nothing, so it reads every run.
  EXPECT_EQ(plan.run("fit").inputs,
            (Ids{"shear[f=0.0,p=50]", "shear[f=0.0,p=100]", "shear[f=0.2,p=50]", "shear[f=0.2,p=100]"}));
}

TEST_F(PlanExpansionTest, ConfigsCarryTheSubstitutedValuesOverTheBaseConfig) {
  const Plan plan = smoke();
  const YAML::Node shear = YAML::Load(plan.run("shear[f=0.2,p=50]").config_yaml);
  EXPECT_EQ(shear["shear"]["confining_pressure_kpa"].Scalar(), "50");
  // Base keys survive the merge, with their text as written.
  EXPECT_EQ(shear["shear"]["final_axial_strain"].Scalar(), "0.20");
  EXPECT_EQ(shear["specimen"]["fines_content"].Scalar(), "0.05");
  EXPECT_EQ(shear["material"]["damping"].Scalar(), "0.7");
  const YAML::Node pack = YAML::Load(plan.run("pack[f=0.2]").config_yaml);
  EXPECT_EQ(pack["specimen"]["fines_content"].Scalar(), "0.2");
  EXPECT_EQ(pack["specimen"]["coarse_count"].Scalar(), "100");
  // "${pressures}" alone takes the whole list.
  const YAML::Node consolidate = YAML::Load(plan.run("consolidate[f=0.0]").config_yaml);
  ASSERT_TRUE(consolidate["consolidate"]["pressures_kpa"].IsSequence());
  EXPECT_EQ(consolidate["consolidate"]["pressures_kpa"][1].Scalar(), "100");
  // The stage's inline config merges in beside the base sections.
  const YAML::Node fit = YAML::Load(plan.run("fit").config_yaml);
  EXPECT_EQ(fit["fit"]["model"].Scalar(), "eq10");
  EXPECT_EQ(fit["shear"]["confining_pressure_kpa"].Scalar(), "100");
}

TEST_F(PlanExpansionTest, StageConfigMergesKeyByKeyAndSetComesLast) {
  write("stage.yaml", "shear: {final_axial_strain: 0.1, rate: 40}\nmaterial: {friction: 0.3}\n");
  const Plan plan = load(R"(config:
  shear: {final_axial_strain: 0.2, confining_pressure_kpa: 100}
  material: {friction: 0.5, damping: 0.7}
  list: [1, 2, 3]
stages:
  a:
    program: prog
    config: stage.yaml
    set:
      shear.rate: 80
      list: [4]
      numerics.timestep_safety: 0.1
)");
  EXPECT_EQ(plan.runs[0].config_yaml,
            "list: [4]\n"
            "material:\n  damping: 0.7\n  friction: 0.3\n"
            "numerics:\n  timestep_safety: 0.1\n"
            "shear:\n  confining_pressure_kpa: 100\n  final_axial_strain: 0.1\n  rate: 80\n");
}

TEST_F(PlanExpansionTest, EqualFilesGiveEqualConfigsWhateverTheirKeyOrder) {
  const Plan first = smoke();
  write("base.yaml",
        "material: {damping: 0.7, friction: 0.5}\nshear:\n  final_axial_strain: 0.20\n"
        "  confining_pressure_kpa: 100\nspecimen: {coarse_count: 100, fines_content: 0.05}\n");
  std::string reordered = kSmokeLike;
  const std::string fit = "    config:\n      fit: {model: eq10}\n";
  reordered.replace(reordered.find(fit), fit.size(), "");
  reordered.replace(reordered.find("    inputs: [shear]\n"), 0, fit);
  const Plan second = load(reordered);
  ASSERT_EQ(first.runs.size(), second.runs.size());
  for (std::size_t i = 0; i < first.runs.size(); ++i) {
    EXPECT_EQ(first.runs[i].config_yaml, second.runs[i].config_yaml) << first.runs[i].id;
  }
  EXPECT_EQ(smoke().runs.back().config_yaml, first.runs.back().config_yaml);
}

TEST_F(PlanExpansionTest, PlanKnowsItsNameChecksAndGoldenFile) {
  const Plan plan = smoke();
  EXPECT_EQ(plan.file, file("pipe.yaml"));
  EXPECT_EQ(plan.name, "pipe");
  EXPECT_EQ(plan.directory, dir_.string());
  EXPECT_EQ(plan.golden_file, (dir_.parent_path() / "golden" / "pipe.yaml").string());
  ASSERT_EQ(plan.checks.count("shear"), 1u);
  const auto& checks = plan.checks.at("shear");
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0].name, "peak_stress_ratio");
  EXPECT_EQ(checks[0].tolerance.absolute, 0.01);
  EXPECT_EQ(checks[0].tolerance.relative, 0.0);
  EXPECT_EQ(checks[1].name, "/shear/axial_strain");
  EXPECT_EQ(checks[1].tolerance.relative, 1.0e-6);
  EXPECT_EQ(checks[1].tolerance.absolute, 1e-9);
  const Plan custom = load("golden: refs/here\nstages:\n  a: {program: p}\n");
  EXPECT_EQ(custom.golden_file, (dir_ / "refs" / "here" / "pipe.yaml").string());
}

TEST_F(PlanExpansionTest, StagesComeAfterTheirInputsAndOtherwiseInFileOrder) {
  const Plan plan = load(R"(stages:
  report: {program: r, inputs: [fit, pack]}
  fit: {program: f, inputs: [shear]}
  pack: {program: p}
  shear: {program: s, inputs: [pack]}
  lone: {program: l}
)");
  EXPECT_EQ(ids_of(plan), (Ids{"pack", "shear", "fit", "report", "lone"}));
}

TEST_F(PlanExpansionTest, WhereSelectsRunsByValue) {
  const Plan plan = load(R"(vars:
  reference: 100
stages:
  shear:
    program: s
    foreach: {f: [0.1, 0.2], p: [50, 100.0, 200]}
  micro:
    program: m
    foreach: {f: [0.1, 0.2]}
    inputs:
      - {stage: shear, where: {p: 100}}
      - stage: shear
        where: {p: "${reference}", f: 0.1}
  fit:
    program: f
    inputs: [{stage: shear, where: {p: 2e2}}]
)");
  // 100 matches 100.0, and 2e2 matches 200: numbers compare by value.
  EXPECT_EQ(plan.run("micro[f=0.2]").inputs, (Ids{"shear[f=0.2,p=100.0]", "shear[f=0.1,p=100.0]"}));
  EXPECT_EQ(plan.run("fit").inputs, (Ids{"shear[f=0.1,p=200]", "shear[f=0.2,p=200]"}));
}

TEST_F(PlanExpansionTest, SharedVariablesMatchNumericallyEqualSpellings) {
  const Plan plan = load(R"(stages:
  consolidate: {program: c, foreach: {f: [0.2, 0.50]}}
  shear:
    program: s
    foreach: {f: [0.20, 0.5], p: [1, 2, 3]}
    inputs: [consolidate]
)");
  EXPECT_EQ(plan.run("shear[f=0.20,p=3]").inputs, Ids{"consolidate[f=0.2]"});
  EXPECT_EQ(plan.run("shear[f=0.5,p=1]").inputs, Ids{"consolidate[f=0.50]"});
  EXPECT_EQ(plan.runs.size(), 8u);
}

// Zipped foreach values: a list of mappings, each one matrix point whose keys
// all become the run's variables (Table 3: each fines content has its own
// particle count).
TEST_F(PlanExpansionTest, ZippedForeachValuesVaryTogether) {
  const Plan plan = load(R"(vars:
  specimens:
    - {f: 0.00, coarse: 14169}
    - {f: 0.05, coarse: 3775}
  pressures: [10, 20]
stages:
  pack:
    program: triax-pack
    foreach: {specimen: "${specimens}"}
    set: {specimen.fines_content: "${f}", specimen.coarse_count: "${coarse}"}
  consolidate:
    program: triax-consolidate
    foreach: {specimen: "${specimens}"}
    inputs: [pack]
  shear:
    program: triax-shear
    foreach: {specimen: "${specimens}", p: "${pressures}"}
    inputs: [consolidate]
    set: {shear.confining_pressure_kpa: "${p}"}
  micro:
    program: triax-micro
    foreach:
      specimen: [{coarse: 3775, f: 0.05}, {coarse: 14169, f: 0.00}]
    inputs: [{stage: shear, where: {p: 20}}]
  fit:
    program: triax-fit
    inputs: [{stage: shear, where: {f: 0.05}}]
)");
  EXPECT_EQ(ids_of(plan),
            (Ids{"pack[f=0.00,coarse=14169]", "pack[f=0.05,coarse=3775]", "consolidate[f=0.00,coarse=14169]",
                 "consolidate[f=0.05,coarse=3775]", "shear[f=0.00,coarse=14169,p=10]",
                 "shear[f=0.00,coarse=14169,p=20]", "shear[f=0.05,coarse=3775,p=10]", "shear[f=0.05,coarse=3775,p=20]",
                 "micro[coarse=3775,f=0.05]", "micro[coarse=14169,f=0.00]", "fit"}));
  // The group's name is no variable; its elements' keys are.
  EXPECT_EQ(plan.run("shear[f=0.05,coarse=3775,p=10]").matrix,
            (std::map<std::string, std::string>{{"coarse", "3775"}, {"f", "0.05"}, {"p", "10"}}));
  EXPECT_EQ(plan.run("consolidate[f=0.05,coarse=3775]").inputs, Ids{"pack[f=0.05,coarse=3775]"});
  EXPECT_EQ(plan.run("shear[f=0.00,coarse=14169,p=20]").inputs, Ids{"consolidate[f=0.00,coarse=14169]"});
  // Inputs match by the shared variables, whichever order a stage writes them in.
  EXPECT_EQ(plan.run("micro[coarse=14169,f=0.00]").inputs, Ids{"shear[f=0.00,coarse=14169,p=20]"});
  EXPECT_EQ(plan.run("fit").inputs, (Ids{"shear[f=0.05,coarse=3775,p=10]", "shear[f=0.05,coarse=3775,p=20]"}));
  const YAML::Node pack = YAML::Load(plan.run("pack[f=0.05,coarse=3775]").config_yaml);
  EXPECT_EQ(pack["specimen"]["fines_content"].Scalar(), "0.05");
  EXPECT_EQ(pack["specimen"]["coarse_count"].Scalar(), "3775");
  EXPECT_EQ(plan.run("pack[f=0.00,coarse=14169]").config_yaml,
            "specimen:\n  coarse_count: 14169\n  fines_content: 0.00\n");
  EXPECT_EQ(plan.run("shear[f=0.00,coarse=14169,p=20]").config_yaml, "shear:\n  confining_pressure_kpa: 20\n");
}

TEST_F(PlanExpansionTest, ZippedElementsMayWriteTheirKeysInAnyOrder) {
  const Plan plan = load(R"(stages:
  a:
    program: prog
    foreach: {s: [{f: 0.1, n: 5}, {n: 7, f: 0.2}]}
    config: {x: "${f}_${n}"}
)");
  // Ids follow the first element's key order.
  EXPECT_EQ(ids_of(plan), (Ids{"a[f=0.1,n=5]", "a[f=0.2,n=7]"}));
  EXPECT_EQ(plan.run("a[f=0.2,n=7]").config_yaml, "x: 0.2_7\n");
}

TEST(SameScalar, EqualTextOrEqualDecimalNumbers) {
  EXPECT_TRUE(same_scalar("100", "100.0"));
  EXPECT_TRUE(same_scalar("1e2", "+100"));
  EXPECT_TRUE(same_scalar(".5", "0.50"));
  EXPECT_TRUE(same_scalar("-0", "0"));
  EXPECT_TRUE(same_scalar("eq10", "eq10"));
  EXPECT_FALSE(same_scalar("0.1", "0.10000001"));
  EXPECT_FALSE(same_scalar("1e2", "1e2x"));
  EXPECT_FALSE(same_scalar(".inf", "inf"));
  EXPECT_FALSE(same_scalar("nan", "nan0"));
  EXPECT_FALSE(decimal_number("+-1"));
  EXPECT_FALSE(decimal_number("0x10"));
  EXPECT_FALSE(decimal_number(""));
}

TEST_F(PlanExpansionTest, ForeachShadowsVarsAndTextSubstitutionFillsLongerStrings) {
  const Plan plan = load(R"(vars:
  p: 7
  tag: demo
stages:
  a:
    program: prog
    foreach: {p: [1, 2]}
    config:
      out: {name: "${tag}_p${p}", p: "${p}", q: "${tag}"}
)");
  const YAML::Node config = YAML::Load(plan.run("a[p=2]").config_yaml);
  EXPECT_EQ(config["out"]["name"].Scalar(), "demo_p2");
  EXPECT_EQ(config["out"]["p"].Scalar(), "2");
  EXPECT_EQ(config["out"]["q"].Scalar(), "demo");
}

TEST_F(PlanExpansionTest, QuotingInTheFileDoesNotChangeTheConfig) {
  const Plan quoted = load("stages:\n  a:\n    program: p\n    config: {x: \"100\", y: 'abc'}\n");
  const Plan plain = load("stages:\n  a:\n    program: p\n    config: {y: abc, x: 100}\n");
  EXPECT_EQ(quoted.runs[0].config_yaml, plain.runs[0].config_yaml);
  EXPECT_EQ(plain.runs[0].config_yaml, "x: 100\ny: abc\n");
}

TEST_F(PlanExpansionTest, SectionsKeepOnlyWhatTheStageReads) {
  write("base.yaml", kBaseConfig);
  const char* const file = R"(config: base.yaml
stages:
  pack:
    program: triax-pack
    sections: [specimen, material]
    set: {specimen.coarse_count: 7}
  shear:
    program: triax-shear
    inputs: [pack]
)";
  const Plan plan = load(file);
  const YAML::Node pack = YAML::Load(plan.run("pack").config_yaml);
  EXPECT_EQ(pack["specimen"]["coarse_count"].as<int>(), 7);
  EXPECT_EQ(pack["material"]["friction"].as<double>(), 0.5);
  EXPECT_FALSE(pack["shear"]) << plan.run("pack").config_yaml;
  EXPECT_TRUE(YAML::Load(plan.run("shear").config_yaml)["shear"]);
  // A shear key changed in the base config leaves the pack's config (its key) alone.
  std::string base = kBaseConfig;
  base.replace(base.find("final_axial_strain: 0.20"), 24, "final_axial_strain: 0.10");
  write("base.yaml", base);
  const Plan changed = load(file);
  EXPECT_EQ(changed.run("pack").config_yaml, plan.run("pack").config_yaml);
  EXPECT_NE(changed.run("shear").config_yaml, plan.run("shear").config_yaml);
  // A set into a section the stage does not get is refused where it is written.
  EXPECT_TRUE(testing::contains(error(R"(stages:
  pack:
    program: triax-pack
    sections: [specimen]
    set: {shear.final_axial_strain: 0.1}
)"), "pipe.yaml:5:11: set key in section 'shear'"));
  EXPECT_TRUE(testing::contains(error("stages:\n  pack:\n    program: triax-pack\n    sections: shear\n"),
                       "pipe.yaml:4:15: sections must be a non-empty list"));
}

TEST_F(PlanExpansionTest, ResourcesGoToEveryRunOfTheStageAndNotIntoItsConfig) {
  const std::string text =
      "stages:\n"
      "  a:\n"
      "    program: p\n"
      "    foreach: {v: [1, 2]}\n"
      "    config: {x: {v: 1}}\n"
      "    resources: {cpus: 4, memory: 4G, time: \"02:00:00\"}\n"
      "  b: {program: p, inputs: [a], resources: {time: 1-12, memory: 2048}}\n"
      "  c: {program: p}\n";
  const Plan plan = load(text);
  for (const char* id : {"a[v=1]", "a[v=2]"}) {
    EXPECT_EQ(plan.run(id).resources.cpus, 4);
    EXPECT_EQ(plan.run(id).resources.memory, "4G");
    EXPECT_EQ(plan.run(id).resources.time, "02:00:00");
  }
  EXPECT_EQ(plan.run("b").resources, (Resources{0, "2048", "1-12"}));
  EXPECT_TRUE(plan.run("c").resources.empty());
  // Not part of the configuration, so not of the key: the same file without
  // resources gives the same config text.
  std::string without = text;
  without.erase(without.find("    resources:"), std::string("    resources: {cpus: 4, memory: 4G, time: \"02:00:00\"}\n").size());
  const Plan bare = load(without);
  EXPECT_EQ(bare.run("a[v=2]").config_yaml, plan.run("a[v=2]").config_yaml);
  EXPECT_EQ(plan.run("a[v=2]").config_yaml.find("resources"), std::string::npos);
  for (const char* time : {"30", "30:00", "02:00:00", "2-0", "2-12:30", "2-12:30:00"})
    EXPECT_EQ(load("stages:\n  a: {program: p, resources: {time: \"" + std::string(time) + "\"}}\n").run("a").resources.time,
              time);
}

}  // namespace
}  // namespace triax::pipeline
