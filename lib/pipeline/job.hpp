#pragma once
// `triax job FILE RUN_ID [--store S]`: one run of a plan, as a SLURM job
// runs it (README "Running on a cluster"). Submitted by `triax run
// --executor slurm` with its inputs' jobs as afterok dependencies, so its
// inputs are in the store when it starts; it computes its key from their
// published outputs, like the local executor does, and does what the local
// executor would do with that one run: nothing if fresh, else run the
// program in STORE/tmp/KEY.PID and publish it to STORE/runs/KEY by rename.
#include <ostream>
#include <string>

#include "pipeline/commands.hpp"
#include "pipeline/plan.hpp"

namespace triax::pipeline {

// Runs plan.run(run_id) into the store of `workspace`; progress, the
// outcome and any error go to `log` (the job's SLURM log). Returns the
// job's exit status:
//   0    the run ran and was published, or was already fresh (early
//        cutoff: nothing was run)
//   1    it could not be done: the program failed (its log is kept in
//        STORE/failed/KEY/log.txt and named in `log`), an input is not
//        fresh in the store ("input X is not in the store (...)"), the
//        store lock was not had within the timeout, or the store could not
//        be written
//   2    bad input: no run RUN_ID in the plan, a program not found
//   143  stopped by SIGTERM (scancel, time limit) or SIGINT: the signal
//        was forwarded to the program, its run directory removed, nothing
//        published or recorded
// Locks: STORE/lock is taken SHARED (flock LOCK_SH), waiting up to
// JobSettings::lock_timeout_seconds (60) for an exclusive holder (a
// submitter, a local `triax run` / `triax bless`), so any number of jobs
// run at once while no exclusive holder can. STORE/tmp is not cleared
// (other jobs run there). While it runs KEY a job holds an exclusive flock
// of STORE/tmp/KEY.lock (unlinked when done): a second job of the same key
// waits for it and is then fresh; the holder removes what killed attempts
// at KEY left in STORE/tmp (KEY, KEY.*) and runs in a fresh
// STORE/tmp/KEY.PID, published by rename to STORE/runs/KEY.
// The run's entry (also for a fresh run) is merged into the plan's lock
// file (lock_path_for(plan)) under an exclusive flock of LOCKFILE.flock
// (lock_file.hpp: record_lock_entry), so concurrent jobs keep each other's
// entries; the by-name link is updated as by `triax run`.
// Threads: --threads $SLURM_CPUS_PER_TASK if set (a positive number), else
// every core of the node. The program's command line is the local
// executor's (prepare_stage_run in executor.hpp).
int run_job(const Plan& plan, const Workspace& workspace, const std::string& run_id, std::ostream& log);

struct JobSettings {
  double lock_timeout_seconds = 60.0;  // for the shared store lock
};
// The same with settings (tests: a short lock timeout).
int run_job(const Plan& plan, const Workspace& workspace, const std::string& run_id, std::ostream& log,
            const JobSettings& settings);

}  // namespace triax::pipeline
