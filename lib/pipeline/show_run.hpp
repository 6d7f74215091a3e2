#pragma once
// `triax show FILE RUN_ID`: what made one run, for a reader auditing a
// number (a peak stress ratio in the report) back to everything that
// produced it. For the run and, recursively, each of its inputs: its status,
// program and version, run key, output file with its data hash and the
// hash its reader's provenance recorded, the run's folder in the store and
// the files in it, and its resolved configuration.
#include <ostream>
#include <string>

#include "pipeline/commands.hpp"
#include "pipeline/plan.hpp"

namespace triax::pipeline {

// 0, or 2 (InputError) for a run id the plan does not have.
int show_run(const Plan& plan, const Workspace& workspace, const std::string& run_id, std::ostream& out);

}  // namespace triax::pipeline
