#pragma once
// A small SLURM client for `triax run --executor slurm` and `triax status`:
// sbatch, squeue, scontrol and scancel run as child processes (fork/exec,
// no shell) through a CommandRunner, which the tests replace by a fake
// that answers as the commands would.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace triax::pipeline {

struct CommandResult {
  int exit_code = 0;  // 127 when the program could not be started
  std::string out;    // stdout
  std::string err;    // stderr
};

class CommandRunner {
 public:
  virtual ~CommandRunner() = default;
  // Runs argv (argv[0] looked up on PATH) with `input` on its stdin and
  // waits for it.
  virtual CommandResult run(const std::vector<std::string>& argv, const std::string& input) = 0;
};

// fork/exec(vp) with pipes for stdin, stdout and stderr.
class ProcessCommandRunner : public CommandRunner {
 public:
  CommandResult run(const std::vector<std::string>& argv, const std::string& input) override;
};

// sbatch (or another command) failed: its stderr.
class SlurmError : public std::runtime_error {
 public:
  explicit SlurmError(const std::string& message) : std::runtime_error(message) {}
};

// What SLURM says of one job.
struct JobState {
  std::string state;      // PENDING, RUNNING, COMPLETED, FAILED, CANCELLED, TIMEOUT, ...; "UNKNOWN" if forgotten
  std::string reason;     // squeue's %r / scontrol's Reason ("None" dropped)
  std::string exit_code;  // scontrol's ExitCode "1:0", if known
};

// Not yet ended: pending, running, or still finishing (COMPLETING), so it
// may still hold the store lock or write in STORE/tmp.
bool is_live(const std::string& state);

class SlurmClient {
 public:
  explicit SlurmClient(CommandRunner& runner) : runner_(runner) {}
  // `sbatch --parsable ARGS` with the job script on stdin; the job id.
  std::string submit(const std::vector<std::string>& sbatch_arguments, const std::string& script);
  // The state of each job SLURM still knows: squeue for the queue (and
  // recently ended jobs), `scontrol show job -o ID` for the ones squeue
  // no longer lists. Jobs neither knows are absent from the answer.
  std::map<std::string, JobState> states(const std::vector<std::string>& job_ids);
  void cancel(const std::vector<std::string>& job_ids);

 private:
  CommandRunner& runner_;
};

// The words of `scontrol show job -o` ("JobState=COMPLETED Reason=None
// ..."): KEY -> VALUE.
std::map<std::string, std::string> scontrol_fields(const std::string& line);


}  // namespace triax::pipeline
