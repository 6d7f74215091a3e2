// The plan as Graphviz DOT, for `triax graph`.
#include <string>

#include "pipeline/plan.hpp"

namespace triax::pipeline {
namespace {

// A DOT quoted string: ids carry '[', '=' and ',', which DOT would not take bare.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '\n') {
      out += "\\n";  // DOT's line break in a label
      continue;
    }
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string plan_dot(const Plan& plan) {
  std::string out = "digraph " + quoted(plan.name) + " {\n  rankdir=LR;\n  node [shape=box];\n";
  // Runs of a stage are consecutive in the plan, so each cluster is one stretch.
  for (std::size_t first = 0; first < plan.runs.size();) {
    const std::string& stage = plan.runs[first].stage;
    out += "  subgraph " + quoted("cluster_" + stage) + " {\n    label=" + quoted(stage) + ";\n";
    std::size_t next = first;
    for (; next < plan.runs.size() && plan.runs[next].stage == stage; ++next) {
      const PlannedRun& run = plan.runs[next];
      out += "    " + quoted(run.id) + " [label=" + quoted(run.id + "\n" + run.program) + "];\n";
    }
    out += "  }\n";
    first = next;
  }
  for (const auto& run : plan.runs) {
    for (const auto& input : run.inputs) out += "  " + quoted(input) + " -> " + quoted(run.id) + ";\n";
  }
  return out + "}\n";
}

}  // namespace triax::pipeline
