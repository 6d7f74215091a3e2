#pragma once
// What each `triax` subcommand does, behind pipeline/main.cpp (which only
// parses options). Each returns the exit status: 0 success, 1 failures or
// regressions (or a store in use), 130 interrupted; bad input is a
// triax::InputError for the main to report (exit 2).
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/plan.hpp"
#include "pipeline/program_lookup.hpp"

namespace triax::pipeline {

class SlurmClient;

// Where a command finds the store and the programs.
struct Workspace {
  std::string store_root;  // absolute
  ProgramLookup programs;
};

// --store DIR if given, else $TRIAX_STORE, else ./.triax; programs beside
// the running executable, then on PATH.
Workspace default_workspace(const std::string& store_option);

// `triax run`: progress and the summary go to `log`.
int run_pipeline(const Plan& plan, const Workspace& workspace, int jobs, const std::vector<std::string>& targets,
                 std::ostream& log);
// `triax status`: one line per run, fresh or why not; for the runs of the
// plan's latest SLURM submission (STORE/slurm/PLAN/jobs.yaml) also the
// job id, its state and its log. `slurm` null: the real sbatch/squeue.
int show_status(const Plan& plan, const Workspace& workspace, std::ostream& out, SlurmClient* slurm = nullptr,
                bool in_full = false);
// `triax check`: the comparison table; 1 on any failure or missing run.
int check_pipeline(const Plan& plan, const Workspace& workspace, std::ostream& out);
// `triax bless`: writes the golden file, lists what changed.
int bless_pipeline(const Plan& plan, const Workspace& workspace, const std::vector<std::string>& targets,
                   std::ostream& out);

}  // namespace triax::pipeline
