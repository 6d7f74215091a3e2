#pragma once
// `triax run FILE --executor slurm`: the submitter (README "Running on a
// cluster"). Every run that is not known to be fresh becomes one sbatch
// job running `triax job FILE RUN_ID --store STORE` (job.hpp), with its
// submitted inputs' jobs as afterok dependencies and
// --kill-on-invalid-dep=yes, so SLURM cancels the dependents of a failed
// job and runs the rest. What was submitted is kept in
// STORE/slurm/PLAN/jobs.yaml, which `triax status` reads to show the jobs.
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/commands.hpp"
#include "pipeline/executor.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/slurm_client.hpp"
#include "pipeline/status.hpp"
#include "pipeline/store.hpp"

namespace triax::pipeline {

struct SlurmSettings {
  std::string triax_program;          // absolute path of triax, for the job script
  std::string partition;              // --partition, if not empty
  std::string account;                // --account, if not empty
  std::vector<std::string> options;   // --slurm-opt KEY=VALUE, given to sbatch as --KEY=VALUE
  bool wait = false;                  // poll until every job ended, then summarise
  double poll_seconds = 2.0;
};

// One submitted run in jobs.yaml.
struct SubmittedJob {
  std::string run_id;
  std::string job_id;
  std::string submitted;            // UTC, ISO 8601
  std::string log;                  // the job's SLURM log (stdout and stderr of `triax job`)
  std::vector<std::string> inputs;  // the run's inputs that were submitted with it (its afterok jobs)
  bool operator==(const SubmittedJob&) const = default;
};

// STORE/slurm/PLAN/jobs.yaml: the latest submission of a plan, in plan order.
//   submitted: 2026-12-13T11:30:00Z
//   jobs:
//     - run: consolidate
//       job: "124"
//       submitted: 2026-12-13T11:30:00Z
//       log: /store/slurm/chain/consolidate.124.log
//       inputs: [pack]
struct JobsFile {
  std::string submitted;
  std::vector<SubmittedJob> jobs;
  const SubmittedJob* find(const std::string& run_id) const;
  bool operator==(const JobsFile&) const = default;
};

std::string slurm_dir(const Plan& plan, const Store& store);  // STORE/slurm/PLAN
std::string jobs_path(const Plan& plan, const Store& store);  // STORE/slurm/PLAN/jobs.yaml
// An absent file is an empty JobsFile; a malformed one an InputError.
JobsFile read_jobs_file(const std::string& path);
void write_jobs_file(const std::string& path, const JobsFile& jobs);  // atomically

// The arguments after `sbatch --parsable` for one run: --job-name,
// --output, --chdir, --dependency / --kill-on-invalid-dep, resources,
// --partition / --account, the --slurm-opt options.
std::vector<std::string> sbatch_arguments(const Plan& plan, const PlannedRun& run, const Store& store,
                                          const std::vector<std::string>& dependency_jobs,
                                          const SlurmSettings& settings);
// The job script: `exec TRIAX job FILE RUN_ID --store STORE`.
std::string job_script(const Plan& plan, const PlannedRun& run, const Store& store, const SlurmSettings& settings);

// A submitted run as it stands: SLURM's state, or the store's word when
// SLURM forgot the job, and whether it was cancelled for a failed input.
struct JobView {
  SubmittedJob job;
  JobState slurm;             // "UNKNOWN" when neither SLURM nor the store says
  bool ended = false;
  bool completed = false;     // ended COMPLETED
  std::string failed_input;   // not empty: cancelled because this input's job did not complete
  std::string failed_input_state;  // that input's state
  std::string state_text() const;  // "RUNNING", "CANCELLED(dependency)", "FAILED (exit 1:0)"
};

// The jobs of `jobs` as SLURM (then the store) sees them now, in its order.
std::vector<JobView> view_jobs(const Plan& plan, const JobsFile& jobs, const Workspace& workspace,
                               SlurmClient& slurm);

// `triax run --executor slurm`. 0: submitted (or, with --wait, every run
// ended fresh); 1: an earlier submission's jobs are still live, sbatch
// failed, or (--wait) a run failed or was cancelled.
int submit_pipeline(const Plan& plan, const Workspace& workspace, const std::vector<std::string>& targets,
                    const SlurmSettings& settings, SlurmClient& slurm, std::ostream& log);

// For `triax status`: run id -> the status text of runs of the latest
// submission, replacing describe()'s: "missing; job 124 RUNNING, log:
// PATH", "cancelled: input pack failed; job 125 CANCELLED(dependency),
// log: PATH". Empty when the plan was never submitted.
std::map<std::string, std::string> job_status_lines(const Plan& plan, const Workspace& workspace,
                                                    const std::vector<RunStatus>& statuses, SlurmClient& slurm);

}  // namespace triax::pipeline
