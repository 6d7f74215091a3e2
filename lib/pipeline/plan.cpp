#include "pipeline/plan.hpp"

#include <optional>
#include <set>
#include <utility>
#include <vector>
#include <stdexcept>

#include "core/input_error.hpp"
#include "pipeline/scalar_number.hpp"

namespace triax::pipeline {
namespace {

// "stage[k=v,...]" split at its brackets and commas; nullopt if it has none.
struct RunIdParts {
  std::string stage;
  std::vector<std::pair<std::string, std::string>> values;
};
std::optional<RunIdParts> run_id_parts(const std::string& id) {
  const std::size_t open = id.find('[');
  if (open == std::string::npos || id.empty() || id.back() != ']') return std::nullopt;
  RunIdParts parts{id.substr(0, open), {}};
  const std::string inside = id.substr(open + 1, id.size() - open - 2);
  std::size_t start = 0;
  while (start <= inside.size()) {
    const std::size_t comma = std::min(inside.find(',', start), inside.size());
    const std::string item = inside.substr(start, comma - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) return std::nullopt;
    parts.values.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    start = comma + 1;
  }
  return parts;
}

// A target names a run: the same id, or the same stage and keys with values
// that are equal as text or as numbers ("shear[f=0,p=100]" is
// "shear[f=0.0,p=100]"), as where: compares them.
bool names_run(const std::string& target, const std::string& id) {
  if (target == id) return true;
  const auto a = run_id_parts(target), b = run_id_parts(id);
  if (!a || !b || a->stage != b->stage || a->values.size() != b->values.size()) return false;
  for (std::size_t k = 0; k < a->values.size(); ++k)
    if (a->values[k].first != b->values[k].first || !same_scalar(a->values[k].second, b->values[k].second))
      return false;
  return true;
}

}  // namespace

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
      if (!names_run(target, run.id) && run.stage != target) continue;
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
