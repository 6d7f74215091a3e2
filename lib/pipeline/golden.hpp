#pragma once
// Golden regression: `triax check` compares the store's outputs with the
// golden file (identical hash first, then every checked quantity within
// its tolerance); `triax bless` writes the store's outputs into it.
#include <string>
#include <vector>

#include "pipeline/golden_file.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/status.hpp"
#include "pipeline/store.hpp"

namespace triax::pipeline {

// One quantity of one run, as a row of the table. For a quantity with many
// elements, the element that is worst against its tolerance ("name[3]").
struct QuantityCheck {
  std::string quantity;
  std::string golden;
  std::string got;
  std::string difference;
  std::string tolerance;
  bool ok = false;
};

enum class Verdict {
  identical,         // the output hash is the blessed one
  within_tolerance,  // another hash, every quantity within its tolerance
  fail,              // a quantity outside its tolerance (or nothing to compare)
  missing,           // no fresh output to compare, or no golden entry
};

struct RunCheck {
  std::string id;
  Verdict verdict = Verdict::missing;
  std::string note;  // why missing or failing, when no quantity row says it
  std::vector<QuantityCheck> quantities;
};

struct CheckReport {
  std::vector<RunCheck> runs;  // plan order, then golden runs the plan lacks
  bool passed() const;         // nothing failed or missing
};

// `statuses`: of every run of the plan (survey). Reads the checked
// quantities (plan.checks per stage) of every fresh output whose hash is
// not the blessed one.
CheckReport check_golden(const Plan& plan, const std::vector<RunStatus>& statuses, const Store& store,
                         const GoldenFile& golden);

// "run | quantity | golden | got | difference | tolerance | ok", aligned,
// then a count line.
std::string check_table(const CheckReport& report);

struct BlessResult {
  GoldenFile golden;                 // the file to write
  std::vector<std::string> changes;  // what differs from the old file, one line each
};

// The golden file with the runs of `statuses` blessed from the store: their
// output hash and checked quantities. Other entries are kept, except, when
// whole_plan, those of runs the plan no longer has. Throws
// std::runtime_error naming every run that is not fresh (nothing is
// blessed then).
BlessResult bless_golden(const Plan& plan, const std::vector<RunStatus>& statuses, const Store& store,
                         const GoldenFile& old, bool whole_plan);

}  // namespace triax::pipeline
