#pragma once
// What the plan tests share: pipeline files written into a fresh directory
// per test, and the smoke-like pipeline most of them expand.
#include <fstream>
#include <string>

#include "../io/test_support.hpp"
#include "pipeline/plan.hpp"

namespace triax::pipeline::testing {

using io::testing::error_of;

class PlanTest : public io::testing::FreshDirTest {
 protected:
  // Writes `text` to `name` in the test's directory and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = file(name);
    std::ofstream(path) << text;
    return path;
  }
  Plan load(const std::string& text) const { return load_plan(write("pipe.yaml", text)); }
  // The message of loading `text`, with the directory cut off the front so
  // that expectations read "pipe.yaml:3:5: ...".
  std::string error(const std::string& text) const {
    const std::string path = write("pipe.yaml", text);
    const std::string message = error_of([&] { load_plan(path); });
    const std::string prefix = dir_.string() + "/";
    return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
  }
};

// For messages whose tail is long or from yaml-cpp: the text, shown on failure.
inline ::testing::AssertionResult begins(const std::string& text, const std::string& prefix) {
  if (text.rfind(prefix, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not begin with '" << prefix << "'";
}
inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

// Two fines contents and two pressures through every stage, as the smoke
// pipeline does: one pack and consolidation per f, one shear per (f, p),
// micro per f reading all of that f, one fit over every shear.
inline const char* const kBaseConfig = R"(specimen:
  fines_content: 0.05
  coarse_count: 100
shear:
  confining_pressure_kpa: 100
  final_axial_strain: 0.20
material: {friction: 0.5, damping: 0.7}
)";

inline const char* const kSmokeLike = R"(description: two fines contents, two pressures
vars:
  fines: [0.0, 0.2]
  pressures: [50, 100]
config: base.yaml
stages:
  pack:
    program: triax-pack
    foreach: {f: "${fines}"}
    set:
      specimen.fines_content: ${f}
  consolidate:
    program: triax-consolidate
    foreach: {f: "${fines}"}
    inputs: [pack]
    set:
      consolidate.pressures_kpa: ${pressures}
  shear:
    program: triax-shear
    foreach:
      f: ${fines}
      p: ${pressures}
    inputs: [consolidate]
    set:
      shear.confining_pressure_kpa: ${p}
  micro:
    program: triax-micro
    foreach: {f: "${fines}"}
    inputs: [pack, consolidate, shear]
  fit:
    program: triax-fit
    inputs: [shear]
    config:
      fit: {model: eq10}
check:
  shear:
    peak_stress_ratio: {absolute: 0.01}
    /shear/axial_strain: {relative: 1.0e-6, absolute: 1e-9}
)";

}  // namespace triax::pipeline::testing
