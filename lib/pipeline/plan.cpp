#include "pipeline/plan.hpp"

#include <set>
#include <stdexcept>

#include "dem/input_error.hpp"

namespace triax::pipeline {

std::string SourceLocation::str() const {
  if (line == 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const PlannedRun& Plan::run(const std::string& id) const {
  for (const auto& planned : runs) {
    if (planned.id == id) return planned;
  }
  throw std::out_of_range("no run '" + id + "' in " + file);
}

std::vector<std::string> runs_for_targets(const Plan& plan, const std::vector<std::string>& targets) {
  std::set<std::string> needed;
  for (const auto& target : targets) {
    bool found = false;
    for (const auto& run : plan.runs) {
      if (run.id != target && run.stage != target) continue;
      needed.insert(run.id);
      found = true;
    }
    if (!found) {
      throw InputError(plan.file + ": unknown target '" + target +
                       "', expected a stage name or a run id such as 'shear' or 'shear[f=0.2,p=100]'");
    }
  }
  // Inputs come earlier in plan order, so one backward pass closes the set.
  for (auto run = plan.runs.rbegin(); run != plan.runs.rend(); ++run) {
    if (needed.count(run->id) != 0) needed.insert(run->inputs.begin(), run->inputs.end());
  }
  std::vector<std::string> ids;
  for (const auto& run : plan.runs) {
    if (targets.empty() || needed.count(run.id) != 0) ids.push_back(run.id);
  }
  return ids;
}

}  // namespace triax::pipeline
