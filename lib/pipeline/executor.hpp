#pragma once
// `triax run`: every run that is not fresh is executed, in plan order,
// independent runs in parallel. A run's key is computed only when all its
// inputs are done, from their output hashes, so a rerun that gives the
// same bytes leaves its readers fresh (early cutoff). A failed run blocks
// its readers, transitively, and nothing else. After every run that
// finishes, the lock file is rewritten, so a killed runner keeps every
// finished run.
#include <functional>
#include <string>
#include <vector>

#include "pipeline/launcher.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/program_lookup.hpp"
#include "pipeline/store.hpp"

namespace triax::pipeline {

enum class Outcome { ran, fresh, failed, blocked, interrupted };

struct RunOutcome {
  std::string id;
  Outcome outcome = Outcome::fresh;
  std::string key;
  // ran: why it was run ("missing", "stale: config changed (...)");
  // failed: how it ended ("exit 2"); blocked: "input X failed".
  std::string why;
  std::string log;  // ran, failed: the program's log
  double seconds = 0.0;
  bool checkpoint_kept = false;  // failed, interrupted: in STORE/resume/KEY for the next attempt
};

struct ExecutionSummary {
  std::vector<RunOutcome> runs;  // in the order they were decided
  bool interrupted = false;      // SIGINT or SIGTERM: running programs were stopped, their runs discarded
  std::size_t count(Outcome outcome) const;
  std::vector<std::string> ids(Outcome outcome) const;
};

struct ExecutionSettings {
  int jobs = 1;  // runs at once, >= 1
  // Each program gets --threads T, T = max(1, cores / jobs).
  int threads_per_run = 1;
  // Progress lines: "[3/12] run shear[f=0.2,p=100] (triax-shear): missing",
  // "[3/12] shear[f=0.2,p=100] ok 12.3 s", "... fresh", "... FAILED (exit
  // 2), log: PATH" with the log's last lines, "... blocked: input X failed".
  std::function<void(const std::string& line)> progress = [](const std::string&) {};
};

int threads_per_run(int jobs);

// How a stage run is executed, by `triax run` and by `triax job` alike:
// writes run.config_yaml to RUN_DIR/config.yaml and returns the command
//   PROGRAM --config config.yaml [--in INPUT.h5 ...] --out out.h5 --threads T [--resume]
// in RUN_DIR, its stdout and stderr to RUN_DIR/log.txt. input_outputs: the
// store paths of the inputs' out.h5, in run.inputs order. `resume`: the
// store put a checkpoint of this key in RUN_DIR (Store::take_checkpoint).
Command prepare_stage_run(const PlannedRun& run, const std::string& program_path,
                          const std::vector<std::string>& input_outputs, const std::string& run_dir, int threads,
                          bool resume = false);

// Whether a run that ended so (not made) may have left a checkpoint worth
// resuming: the program stopped (exit 3: a stage writes its checkpoint on
// SIGINT or SIGTERM) or was killed by a signal (its last periodic
// checkpoint). Not a failure with another exit code, which a resumed
// attempt would only repeat.
bool may_resume_after(const ProcessExit& exit);
inline constexpr int kStoppedExitCode = 3;  // the stages' "stopped, checkpoint written"

// Whether the program of a run in run_dir that ended with `exit` made the
// run: exit 0 with out.h5 written. Else `how` says how it ended ("exit 2",
// "killed by signal 15", "exit 0 without writing out.h5").
struct StageEnd {
  bool made = false;
  std::string how;
};
StageEnd stage_end(const ProcessExit& exit, const std::string& run_dir);

// Runs `ids` (plan order with every input included, as runs_for_targets
// gives) into the store, updating the lock file at lock_path. The caller
// holds the store lock (store_lock.hpp). Removes runs a killed runner left
// in STORE/tmp first.
ExecutionSummary execute(const Plan& plan, const std::vector<std::string>& ids, const Store& store,
                         const std::string& lock_path, ProgramIdentities& programs, Launcher& launcher,
                         const ExecutionSettings& settings);

// "3 ran, 8 fresh, 1 failed, 1 blocked" and, for each failed or blocked
// run, a line saying what and where its log is.
std::string summary_text(const ExecutionSummary& summary);

// "12.3 s": a run's duration in progress lines.
std::string seconds_text(double seconds);

// The last `lines` lines of a text file ("" if unreadable).
std::string log_tail(const std::string& path, std::size_t lines);

}  // namespace triax::pipeline
