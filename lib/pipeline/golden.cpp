#include "pipeline/golden.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "core/input_error.hpp"
#include "io/artifact_values.hpp"

namespace triax::pipeline {
namespace {

std::string shown(double value) {
  if (std::isnan(value)) return "nan";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string values_text(const std::vector<double>& values) {
  if (values.size() == 1) return shown(values.front());
  return std::to_string(values.size()) + " values";
}

std::string element_name(const std::string& name, std::size_t size, std::size_t k) {
  return size == 1 ? name : name + "[" + std::to_string(k) + "]";
}

// How far element k is from passing: difference over tolerance (NaN on one
// side only is infinitely far; NaN on both is equal).
double badness(double golden, double got, double tolerance) {
  if (std::isnan(golden) || std::isnan(got)) return std::isnan(golden) && std::isnan(got) ? 0.0 : INFINITY;
  if (golden == got) return 0.0;  // also equal infinities
  const double difference = std::fabs(got - golden);
  if (tolerance > 0.0) return difference / tolerance;
  return difference > 0.0 ? INFINITY : 0.0;
}

QuantityCheck compare(const CheckedQuantity& checked, const std::vector<double>& golden,
                      const std::vector<double>& got) {
  if (golden.size() != got.size())
    return {checked.name, std::to_string(golden.size()) + " values", std::to_string(got.size()) + " values",
            "shape differs", "-", false};
  if (golden.empty()) return {checked.name, "(none)", "(none)", "0", "-", true};
  std::size_t worst = 0;
  double worst_badness = -1.0;
  for (std::size_t k = 0; k < golden.size(); ++k) {
    const double tolerance = std::max(checked.tolerance.absolute, checked.tolerance.relative * std::fabs(golden[k]));
    const double b = badness(golden[k], got[k], tolerance);
    if (b > worst_badness) worst_badness = b, worst = k;
  }
  const double g = golden[worst], x = got[worst];
  const double tolerance = std::max(checked.tolerance.absolute, checked.tolerance.relative * std::fabs(g));
  const double difference = std::isnan(g) && std::isnan(x) ? 0.0 : g == x ? 0.0 : std::fabs(x - g);
  return {element_name(checked.name, golden.size(), worst), shown(g), shown(x), shown(difference), shown(tolerance),
          worst_badness <= 1.0};
}

std::map<std::string, std::vector<double>> quantities_of(const Plan& plan, const PlannedRun& run,
                                                         const std::string& output_path) {
  std::map<std::string, std::vector<double>> values;
  const auto checks = plan.checks.find(run.stage);
  if (checks == plan.checks.end()) return values;
  for (const CheckedQuantity& q : checks->second) values[q.name] = io::read_quantity(output_path, q.name);
  return values;
}

std::map<std::string, const PlannedRun*> index(const Plan& plan) {
  std::map<std::string, const PlannedRun*> by_id;
  for (const PlannedRun& run : plan.runs) by_id[run.id] = &run;
  return by_id;
}

RunCheck check_run(const Plan& plan, const PlannedRun& run, const RunStatus& status, const Store& store,
                   const GoldenRun* blessed) {
  RunCheck check{run.id, Verdict::missing, "", {}};
  if (blessed == nullptr) {
    check.note = "not in the golden file (bless it: triax bless " + plan.file + " " + run.id + ")";
    return check;
  }
  if (status.state != RunState::fresh) {
    check.note = "no fresh output: " + describe(status);
    return check;
  }
  if (status.output_hash == blessed->output) {
    check.verdict = Verdict::identical;
    return check;
  }
  const auto checks = plan.checks.find(run.stage);
  if (checks == plan.checks.end() || checks->second.empty()) {
    check.verdict = Verdict::fail;
    check.note = "output " + status.output_hash + " is not the blessed " + blessed->output +
                 ", and stage " + run.stage + " has no quantities to compare";
    return check;
  }
  check.verdict = Verdict::within_tolerance;
  const std::string output = store.output_path(status.key.key);
  for (const CheckedQuantity& q : checks->second) {
    const auto golden = blessed->quantities.find(q.name);
    QuantityCheck row{q.name, "(not blessed)", "", "-", "-", false};
    try {
      if (golden != blessed->quantities.end()) row = compare(q, golden->second, io::read_quantity(output, q.name));
    } catch (const InputError& unreadable) {
      row.golden = values_text(golden->second);
      row.got = "(unreadable)";
      check.note += (check.note.empty() ? "" : "; ") + std::string(unreadable.what());
    }
    if (!row.ok) check.verdict = Verdict::fail;
    check.quantities.push_back(std::move(row));
  }
  return check;
}

// "q: 0.61 -> 0.62", or for many elements the largest move.
std::string quantity_change(const std::string& name, const std::vector<double>& before,
                            const std::vector<double>& after) {
  if (before.size() != after.size() || after.size() == 1)
    return name + ": " + values_text(before) + " -> " + values_text(after);
  std::size_t worst = 0;
  double largest = -1.0;
  for (std::size_t k = 0; k < after.size(); ++k) {
    const double d = std::isnan(before[k]) != std::isnan(after[k]) ? INFINITY : std::fabs(after[k] - before[k]);
    if (d > largest) largest = d, worst = k;
  }
  return name + ": " + std::to_string(after.size()) + " values, largest change at [" + std::to_string(worst) +
         "]: " + shown(before[worst]) + " -> " + shown(after[worst]);
}

}  // namespace

bool CheckReport::passed() const {
  return std::all_of(runs.begin(), runs.end(), [](const RunCheck& r) {
    return r.verdict == Verdict::identical || r.verdict == Verdict::within_tolerance;
  });
}

CheckReport check_golden(const Plan& plan, const std::vector<RunStatus>& statuses, const Store& store,
                         const GoldenFile& golden) {
  CheckReport report;
  const auto by_id = index(plan);
  for (const RunStatus& status : statuses) {
    const auto blessed = golden.runs.find(status.id);
    report.runs.push_back(check_run(plan, *by_id.at(status.id), status, store,
                                    blessed == golden.runs.end() ? nullptr : &blessed->second));
  }
  for (const auto& [id, run] : golden.runs)
    if (by_id.count(id) == 0)
      report.runs.push_back({id, Verdict::missing, "in the golden file, but the plan has no such run", {}});
  return report;
}

std::string check_table(const CheckReport& report) {
  std::vector<std::vector<std::string>> rows = {{"run", "quantity", "golden", "got", "difference", "tolerance", "ok"}};
  std::size_t counts[4] = {0, 0, 0, 0};
  std::vector<std::string> notes;
  for (const RunCheck& run : report.runs) {
    ++counts[static_cast<int>(run.verdict)];
    if (run.verdict == Verdict::identical) rows.push_back({run.id, "(output hash)", "", "", "", "", "identical"});
    if (run.verdict == Verdict::missing) rows.push_back({run.id, "(output)", "", "", "", "", "missing"});
    if (run.quantities.empty() && run.verdict == Verdict::fail)
      rows.push_back({run.id, "(output hash)", "", "", "", "", "FAIL"});
    for (const QuantityCheck& q : run.quantities)
      rows.push_back({run.id, q.quantity, q.golden, q.got, q.difference, q.tolerance, q.ok ? "ok" : "FAIL"});
    if (!run.note.empty()) notes.push_back(run.id + ": " + run.note);
  }
  std::vector<std::size_t> widths(rows.front().size(), 0);
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  std::string text;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line;
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      std::string cell = rows[r][c];
      if (c + 1 < rows[r].size()) cell.resize(widths[c], ' ');
      line += (c ? " | " : "") + cell;
    }
    text += line + "\n";
    if (r == 0) {
      std::string rule;
      for (std::size_t c = 0; c < widths.size(); ++c) rule += (c ? "-|-" : "") + std::string(widths[c], '-');
      text += rule + "\n";
    }
  }
  for (const std::string& note : notes) text += note + "\n";
  text += std::to_string(counts[0]) + " identical, " + std::to_string(counts[1]) + " within tolerance, " +
          std::to_string(counts[2]) + " failed, " + std::to_string(counts[3]) + " missing: " +
          (report.passed() ? "check passed" : "REGRESSION") + "\n";
  return text;
}

BlessResult bless_golden(const Plan& plan, const std::vector<RunStatus>& statuses, const Store& store,
                         const GoldenFile& old, bool whole_plan) {
  std::string refused;
  for (const RunStatus& status : statuses)
    if (status.state != RunState::fresh) refused += "\n  " + status.id + ": " + describe(status);
  if (!refused.empty())
    throw std::runtime_error("nothing blessed: these runs have no fresh output (run `triax run " + plan.file +
                             "` first):" + refused);

  const auto by_id = index(plan);
  BlessResult result{old, {}};
  std::size_t unchanged = 0;
  for (const RunStatus& status : statuses) {
    const PlannedRun& run = *by_id.at(status.id);
    GoldenRun now{status.output_hash, quantities_of(plan, run, store.output_path(status.key.key))};
    const auto before = old.runs.find(run.id);
    if (before == old.runs.end()) {
      result.changes.push_back(run.id + ": new (output " + now.output + ")");
    } else if (before->second == now) {
      ++unchanged;
    } else {
      const GoldenRun& was = before->second;
      result.changes.push_back(run.id + ": output " + was.output + " -> " + now.output);
      std::set<std::string> names;
      for (const auto& entry : was.quantities) names.insert(entry.first);
      for (const auto& entry : now.quantities) names.insert(entry.first);
      for (const std::string& name : names) {
        const auto a = was.quantities.find(name);
        const auto b = now.quantities.find(name);
        if (a == was.quantities.end())
          result.changes.push_back("    " + name + ": new, " + values_text(b->second));
        else if (b == now.quantities.end())
          result.changes.push_back("    " + name + ": no longer checked");
        else if (a->second != b->second)
          result.changes.push_back("    " + quantity_change(name, a->second, b->second));
      }
    }
    result.golden.runs[run.id] = std::move(now);
  }
  if (whole_plan) {
    for (auto it = result.golden.runs.begin(); it != result.golden.runs.end();) {
      if (by_id.count(it->first) != 0) {
        ++it;
        continue;
      }
      result.changes.push_back(it->first + ": removed (the plan has no such run)");
      it = result.golden.runs.erase(it);
    }
  }
  if (unchanged > 0) result.changes.push_back(std::to_string(unchanged) + " run(s) unchanged");
  return result;
}

}  // namespace triax::pipeline
