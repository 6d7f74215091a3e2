#pragma once
// Starting stage programs and waiting for them, behind an interface so that
// the executor's scheduling can be tested without processes.
#include <signal.h>

#include <optional>
#include <string>
#include <vector>

namespace triax::pipeline {

struct Command {
  std::string program;                 // absolute path of the executable
  std::vector<std::string> arguments;  // after argv[0]
  std::string working_directory;
  std::string log_path;  // receives stdout and stderr (created, truncated)
};

struct ProcessExit {
  int handle = 0;
  int exit_code = 0;    // the program's exit status; 128 + N when killed by signal N
  std::string how;      // "exit 2", "killed by signal 9"
};

class Launcher {
 public:
  virtual ~Launcher() = default;
  // Starts the command; returns a handle for wait()'s answers.
  virtual int start(const Command& command) = 0;
  // Blocks until a started process ends (its exit), or until the runner is
  // asked to stop (SIGINT or SIGTERM): nullopt.
  virtual std::optional<ProcessExit> wait() = 0;
  // Asks every running process to stop (SIGTERM).
  virtual void stop_all() = 0;
  virtual std::size_t running() const = 0;
};

// fork/exec with stdin from /dev/null. While it exists, SIGINT, SIGTERM and
// SIGCHLD are blocked in the runner and taken by wait() (never by a
// handler), so a stop is never lost between checks. Children get the
// default signal mask, and SIGTERM when the runner dies (PR_SET_PDEATHSIG),
// so a SIGKILLed runner leaves no program running.
class ProcessLauncher : public Launcher {
 public:
  ProcessLauncher();
  ~ProcessLauncher() override;
  ProcessLauncher(const ProcessLauncher&) = delete;
  ProcessLauncher& operator=(const ProcessLauncher&) = delete;

  int start(const Command& command) override;
  std::optional<ProcessExit> wait() override;
  void stop_all() override;
  std::size_t running() const override { return children_.size() + ended_.size(); }

 private:
  std::vector<int> children_;     // pids not yet reaped
  std::vector<ProcessExit> ended_;  // reaped, held back behind a stop, for the next wait()
  sigset_t saved_mask_;        // the caller's, restored on destruction
};

}  // namespace triax::pipeline
