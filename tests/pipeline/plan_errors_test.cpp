// Every malformed pipeline file is an InputError at the right line and
// column (1-based), saying what was expected.
#include <gtest/gtest.h>

#include <string>

#include "plan_test_support.hpp"

namespace triax::pipeline {
namespace {

using testing::begins;
using testing::contains;

class PlanErrorTest : public testing::PlanTest {};

TEST_F(PlanErrorTest, UnknownTopLevelKey) {
  EXPECT_EQ(error("stages:\n  a: {program: p}\nstage: {}\n"),
            "pipe.yaml:3:1: unknown key 'stage' (expected one of: description, vars, config, stages, check, golden)");
}

TEST_F(PlanErrorTest, UnknownStageKey) {
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    input: [b]\n"),
            "pipe.yaml:4:5: unknown key 'input' (expected one of: description, program, foreach, inputs, config, set, sections, resources)");
}

TEST_F(PlanErrorTest, BadResources) {
  const auto with = [&](const std::string& resources) {
    return error("stages:\n  a:\n    program: p\n    resources: " + resources + "\n");
  };
  EXPECT_EQ(with("{cpu: 2}"), "pipe.yaml:4:17: unknown key 'cpu' (expected one of: cpus, memory, time)");
  EXPECT_EQ(with("{cpus: 0}"), "pipe.yaml:4:23: cpus of stage 'a' must be an integer >= 1, not 0");
  EXPECT_EQ(with("{cpus: 1.5}"), "pipe.yaml:4:23: cpus of stage 'a' must be an integer >= 1, not 1.5");
  EXPECT_EQ(with("{memory: 4GB}"),
            "pipe.yaml:4:25: memory of stage 'a' must be a size such as 500M, 4G or 2048 (MB), not 4GB");
  EXPECT_TRUE(begins(with("{time: \"2:75:00\"}"),
                     "pipe.yaml:4:23: time of stage 'a' must be a SLURM time limit (MM, MM:SS, HH:MM:SS, D-HH, "
                     "D-HH:MM or D-HH:MM:SS), not 2:75:00"))
      << with("{time: \"2:75:00\"}");
  EXPECT_TRUE(begins(with("{time: 1-2-3}"), "pipe.yaml:4:23: time of stage 'a' must be a SLURM time limit"));
  EXPECT_TRUE(begins(with("4"), "pipe.yaml:4:16: the resources of stage 'a' must be a mapping")) << with("4");
}

TEST_F(PlanErrorTest, MissingProgram) {
  EXPECT_EQ(error("stages:\n  a: {program: p}\n  b:\n    inputs: [a]\n"),
            "pipe.yaml:3:3: stage 'b' has no program, expected 'program: NAME' such as triax-shear");
  EXPECT_TRUE(begins(error("stages:\n  b:\n    program: [x]\n"), "pipe.yaml:3:14: the program of stage 'b' must be"));
}

TEST_F(PlanErrorTest, ForeachNotAList) {
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach:\n      f: 0.2\n"),
                     "pipe.yaml:5:10: foreach variable 'f' must be a list of values such as [0.1, 0.2] or "
                     "\"${name}\" naming a list variable, not 0.2"));
  EXPECT_TRUE(contains(error("vars: {x: 1}\nstages:\n  a:\n    program: p\n    foreach: {f: \"${x}\"}\n"),
                       "pipe.yaml:5:18: foreach variable 'f' must be"));
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach: [f]\n"),
                     "pipe.yaml:4:14: foreach must be a mapping, not [f]"));
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach: {f: []}\n"),
                     "pipe.yaml:4:18: foreach variable 'f' has no values"));
}

TEST_F(PlanErrorTest, UnknownVariable) {
  EXPECT_EQ(error("vars: {fines: [0.1]}\nstages:\n  a:\n    program: p\n    foreach: {f: \"${fine}\"}\n"),
            "pipe.yaml:5:18: unknown variable 'fine' in '${fine}', expected one of: fines");
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    foreach: {f: [1]}\n    set:\n      x.y: run_${g}\n"),
            "pipe.yaml:6:12: unknown variable 'g' in 'run_${g}', expected one of: f");
  // In a config file, the message names that file.
  write("base.yaml", "shear:\n  p: ${q}\n");
  EXPECT_EQ(error("config: base.yaml\nstages:\n  a: {program: p}\n"),
            "base.yaml:2:6: unknown variable 'q' in '${q}', expected none are defined");
}

TEST_F(PlanErrorTest, ListVariableInsideText) {
  EXPECT_TRUE(begins(error("vars: {ps: [1, 2]}\nstages:\n  a:\n    program: p\n    config: {x: \"p${ps}\"}\n"),
                     "pipe.yaml:5:17: variable 'ps' is a list, which fits only a value that is exactly '${ps}'"));
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    config: {x: \"p${open\"}\n"),
                     "pipe.yaml:4:17: '${' without a closing '}'"));
}

TEST_F(PlanErrorTest, ReferenceToUnknownStage) {
  EXPECT_EQ(error("stages:\n  a: {program: p}\n  b:\n    program: q\n    inputs:\n      - a\n      - c\n"),
            "pipe.yaml:7:9: input 'c' of stage 'b' names no stage, expected one of: a, b");
  EXPECT_TRUE(begins(error("stages:\n  a: {program: p}\n  b:\n    program: q\n    inputs: [{stage: x, where: {}}]\n"),
                     "pipe.yaml:5:22: input 'x' of stage 'b' names no stage"));
}

TEST_F(PlanErrorTest, InputSelectingNoRun) {
  const std::string text = R"(stages:
  shear:
    program: s
    foreach: {f: [0.1, 0.2], p: [50, 100]}
  micro:
    program: m
    foreach: {f: [0.1, 0.3]}
    inputs:
      - shear
)";
  EXPECT_EQ(error(text),
            "pipe.yaml:9:9: input shear of run 'micro[f=0.3]' selects no run of stage 'shear', "
            "expected a run with f=0.3");
  EXPECT_EQ(error("stages:\n  s: {program: s, foreach: {p: [1, 2]}}\n  m:\n    program: m\n"
                  "    inputs: [{stage: s, where: {p: 3}}]\n"),
            "pipe.yaml:5:14: input {stage: s, where: {p: 3}} of run 'm' selects no run of stage 's', "
            "expected a run with p=3");
  EXPECT_EQ(error("stages:\n  s: {program: s, foreach: {p: [1, 2]}}\n  m:\n    program: m\n"
                  "    inputs: [{stage: s, where: {q: 3}}]\n"),
            "pipe.yaml:5:33: stage 's' has no foreach variable 'q', expected one of: p");
}

TEST_F(PlanErrorTest, ZippedForeachValues) {
  // Every element has the first element's keys.
  EXPECT_EQ(error("vars:\n  specimens:\n    - {f: 0.0, coarse: 1}\n    - {f: 0.05, n: 2}\n"
                  "stages:\n  a: {program: p, foreach: {s: \"${specimens}\"}}\n"),
            "pipe.yaml:4:7: an element of variable 'specimens' has the keys f, n, "
            "expected the keys of its first element: f, coarse");
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{f: 0.1, n: 1}, {f: 0.2}]\n"),
            "pipe.yaml:5:27: an element of foreach variable 's' has the keys f, "
            "expected the keys of its first element: f, n");
  // Values are single values.
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{f: 0.1, n: [1, 2]}]\n"),
            "pipe.yaml:5:23: 'n' in an element of foreach variable 's' must be a single value, not [1, 2]");
  EXPECT_EQ(error("vars:\n  s:\n    - {f: {a: 1}}\nstages:\n  a: {program: p}\n"),
            "pipe.yaml:3:11: 'f' in an element of variable 's' must be a single value, not {a: 1}");
  // A list holds single values or mappings, not both.
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [0.1, {f: 0.2}]\n"),
            "pipe.yaml:5:16: an element of foreach variable 's' is a mapping but its first element is a single "
            "value, expected all single values or all mappings of the same variables to single values");
  EXPECT_EQ(error("vars:\n  s: [{f: 0.2}, 0.1]\nstages:\n  a: {program: p}\n"),
            "pipe.yaml:2:17: an element of variable 's' is the single value 0.1 but its first element is a mapping, "
            "expected all single values or all mappings of the same variables to single values");
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [[1]]\n"),
                     "pipe.yaml:5:11: an element of foreach variable 's' must be a single value or a mapping"));
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{}]\n"),
                     "pipe.yaml:5:11: an element of foreach variable 's' is an empty mapping"));
  // Keys are variable names, each given by one foreach entry of a stage.
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{1f: 0.1}]\n"),
                     "pipe.yaml:5:12: '1f' is not a variable name"));
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{f: 0.1, n: 1}]\n      f: [1, 2]\n"),
            "pipe.yaml:6:7: foreach variable 'f' gives the matrix variable 'f', which foreach variable 's' (line 5) "
            "gives too, expected each matrix variable from one foreach entry");
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{f: 1}]\n      t: [{g: 1, f: 2}]\n"),
                     "pipe.yaml:6:7: foreach variable 't' gives the matrix variable 'f', which foreach variable 's'"));
  // Each element makes a run id: distinct, and made of file-name characters.
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{f: 0.1, n: 1}, {n: 1.0, f: 0.10}]\n"),
            "pipe.yaml:5:27: foreach variable 's' has the element {n: 1.0, f: 0.10} twice (first at line 5), "
            "expected distinct elements: each run id must be unique");
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach:\n      s: [{f: 0.1, n: a b}]\n"),
                     "pipe.yaml:5:23: the value 'a b' of foreach variable 'n' cannot be part of a run id"));
  // `where` names the zipped variables, not the group.
  EXPECT_EQ(error("stages:\n  s: {program: s, foreach: {g: [{f: 1, n: 2}]}}\n  m:\n    program: m\n"
                  "    inputs: [{stage: s, where: {g: 3}}]\n"),
            "pipe.yaml:5:33: stage 's' has no foreach variable 'g', expected one of: f, n");
}

TEST_F(PlanErrorTest, Cycle) {
  const std::string text = R"(stages:
  pack: {program: p}
  b:
    program: q
    inputs: [pack, c]
  c:
    program: r
    inputs: [d]
  d: {program: s, inputs: [b]}
)";
  EXPECT_EQ(error(text),
            "pipe.yaml:3:3: the stages' inputs form a cycle: b -> d -> c -> b, expected each "
            "stage to read only stages that do not read it");
  EXPECT_TRUE(begins(error("stages:\n  a: {program: p, inputs: [a]}\n"),
                     "pipe.yaml:2:3: the stages' inputs form a cycle: a -> a,"));
}

TEST_F(PlanErrorTest, DuplicateOrUnsafeRunId) {
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    foreach:\n      p: [50, 100, 50.0]\n"),
                     "pipe.yaml:5:20: foreach variable 'p' has the value 50.0 twice (first 50 at line 5)"));
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    foreach:\n      p: [\"a b\"]\n"),
            "pipe.yaml:5:11: the value 'a b' of foreach variable 'p' cannot be part of a run id (a file name), "
            "expected letters, digits and . _ + - only");
  EXPECT_TRUE(begins(error("vars: {dirs: [x/y]}\nstages:\n  a:\n    program: p\n    foreach: {d: \"${dirs}\"}\n"),
                     "pipe.yaml:1:15: the value 'x/y' of foreach variable 'd' cannot be part of a run id"));
  EXPECT_TRUE(begins(error("stages:\n  a: {program: p}\n  a: {program: q}\n"),
                     "pipe.yaml:3:3: duplicate key 'a' in stages (first at line 2)"));
  EXPECT_TRUE(begins(error("stages:\n  a/b: {program: p}\n"), "pipe.yaml:2:3: 'a/b' is not a stage name"));
  EXPECT_TRUE(
      begins(error("vars: {1x: 2}\nstages:\n  a: {program: p}\n"), "pipe.yaml:1:8: '1x' is not a variable name"));
}

TEST_F(PlanErrorTest, ConfigFileMissingOrBroken) {
  EXPECT_EQ(error("stages:\n  a:\n    program: p\n    config: presets/none.yaml\n"),
            "pipe.yaml:4:13: cannot read '" + file("presets/none.yaml") + "', expected a readable YAML file");
  write("bad.yaml", "shear:\n  p: [1, 2\n");
  EXPECT_TRUE(begins(error("config: bad.yaml\nstages:\n  a: {program: p}\n"),
                     "bad.yaml:3:1: YAML syntax error: end of sequence flow not found"));
  write("list.yaml", "- 1\n- 2\n");
  EXPECT_TRUE(begins(error("config: list.yaml\nstages:\n  a: {program: p}\n"),
                     "list.yaml:1:1: the config must be a mapping of sections or the name of a YAML file"));
}

TEST_F(PlanErrorTest, YamlSyntaxError) {
  EXPECT_EQ(error("stages:\n  a: {program: p\n  b: {program: q}\n"),
            "pipe.yaml:3:4: YAML syntax error: end of map flow not found");
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n   bad: 1\n"), "pipe.yaml:4:"));
}

TEST_F(PlanErrorTest, CheckOnUnknownStageOrBadTolerance) {
  EXPECT_EQ(error("stages:\n  a: {program: p}\ncheck:\n  b: {x: {absolute: 1}}\n"),
            "pipe.yaml:4:3: check names no stage 'b', expected one of: a");
  EXPECT_EQ(error("stages:\n  a: {program: p}\ncheck:\n  a: {x: {absolute: -1}}\n"),
            "pipe.yaml:4:21: the absolute tolerance of 'x' must be a number >= 0, not -1");
  EXPECT_TRUE(begins(error("stages:\n  a: {program: p}\ncheck:\n  a: {x: {abs: 1}}\n"),
                     "pipe.yaml:4:11: unknown key 'abs' (expected one of: absolute, relative)"));
}

TEST_F(PlanErrorTest, WrongShapes) {
  EXPECT_EQ(error(""), "pipe.yaml:1:1: the pipeline file is empty, expected a mapping with stages");
  EXPECT_EQ(error("vars: {}\n"), "pipe.yaml:1:1: no 'stages:', expected a mapping of stage names to stages");
  EXPECT_TRUE(begins(error("- a\n"), "pipe.yaml:1:1: a pipeline file must be a mapping, not [a]"));
  EXPECT_TRUE(begins(error("stages:\n  a: triax-pack\n"), "pipe.yaml:2:6: stage 'a' must be a mapping"));
  EXPECT_TRUE(begins(error("stages:\n  a: {program: p, inputs: b}\n"), "pipe.yaml:2:27: inputs must be a list"));
  EXPECT_TRUE(begins(error("stages:\n  a: {program: p, set: {x..y: 1}}\n"),
                     "pipe.yaml:2:25: set key 'x..y' has an empty part"));
  EXPECT_TRUE(begins(error("vars: {v: {a: 1}}\nstages:\n  a: {program: p}\n"),
                     "pipe.yaml:1:11: variable 'v' must be a value or a list of values"));
}

TEST_F(PlanErrorTest, ConfigShapes) {
  EXPECT_TRUE(begins(error("stages:\n  a:\n    program: p\n    config: [1]\n"),
                     "pipe.yaml:4:13: the config must be a mapping of sections or the name of a YAML file, not [1]"));
  // yaml-cpp keeps both entries of a repeated key; the plan refuses it.
  EXPECT_EQ(error("config:\n  shear:\n    p: 1\n    p: 2\nstages:\n  a: {program: p}\n"),
            "pipe.yaml:4:5: duplicate key 'p' in the configuration (first at line 3), expected each key once");
  EXPECT_EQ(error("vars: {ps: [1, 2]}\nstages:\n  s: {program: s, foreach: {p: [1, 2]}}\n"
                  "  m: {program: m, inputs: [{stage: s, where: {p: \"${ps}\"}}]}\n"),
            "pipe.yaml:4:50: where p must be a single value, not [1, 2]");
}

}  // namespace
}  // namespace triax::pipeline
