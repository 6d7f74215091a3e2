#include "pipeline/launcher.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cerrno>
#include <ctime>
#include <stdexcept>

#include "core/process.hpp"

namespace triax::pipeline {
namespace {

sigset_t runner_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGCHLD);
  return set;
}

}  // namespace

ProcessLauncher::ProcessLauncher() {
  const sigset_t set = runner_signals();
  sigprocmask(SIG_BLOCK, &set, &saved_mask_);
}

ProcessLauncher::~ProcessLauncher() {
  stop_all();
  while (!children_.empty()) {
    int status = 0;
    if (waitpid(children_.back(), &status, 0) >= 0 || errno != EINTR) children_.pop_back();
  }
  // A stop that arrived while we were finishing was already acted on, or
  // belongs to no child: consume it rather than die of it on unblocking.
  const sigset_t set = runner_signals();
  const timespec zero{0, 0};
  siginfo_t info;
  while (sigtimedwait(&set, &info, &zero) > 0) {
  }
  sigprocmask(SIG_SETMASK, &saved_mask_, nullptr);
}

int ProcessLauncher::start(const Command& command) {
  core::ChildSetup setup;
  setup.program = command.program;
  setup.arguments = command.arguments;
  setup.working_directory = command.working_directory;
  setup.directory_role = "the run directory";
  setup.parent_death_signal = SIGTERM;
  setup.output_path = command.log_path;
  const pid_t pid = core::spawn(setup, -1, -1, -1);
  children_.push_back(pid);
  return pid;
}

std::optional<ProcessExit> ProcessLauncher::wait() {
  if (running() == 0) throw std::logic_error("ProcessLauncher::wait: nothing is running");
  const sigset_t set = runner_signals();
  sigset_t stops;
  sigemptyset(&stops);
  sigaddset(&stops, SIGINT);
  sigaddset(&stops, SIGTERM);
  const auto stop_pending = [&] {
    const timespec zero{0, 0};
    siginfo_t info;
    return sigtimedwait(&stops, &info, &zero) > 0;
  };
  for (;;) {
    // A stop first: a Ctrl-C reaches the programs too, and one that ends of
    // it must count as stopped, not as failed.
    if (stop_pending()) return std::nullopt;
    if (!ended_.empty()) {
      const ProcessExit exit = ended_.front();
      ended_.erase(ended_.begin());
      return exit;
    }
    for (const pid_t pid : children_) {
      int status = 0;
      const pid_t got = waitpid(pid, &status, WNOHANG);
      if (got != pid) continue;
      children_.erase(std::find(children_.begin(), children_.end(), pid));
      const core::ChildExit ended = core::child_exit(status);
      ProcessExit exit{pid, ended.exit_code, ended.how};
      // The stop may have been sent just after the check above.
      if (exit.exit_code != 0 && stop_pending()) {
        ended_.push_back(exit);
        return std::nullopt;
      }
      return exit;
    }
    // A SIGCHLD that came before this call is still pending, so none is
    // missed; the timeout only guards against a child reaped elsewhere.
    const timespec second{1, 0};
    siginfo_t info;
    const int signal = sigtimedwait(&set, &info, &second);
    if (signal == SIGINT || signal == SIGTERM) return std::nullopt;
  }
}

void ProcessLauncher::stop_all() {
  for (const pid_t pid : children_) kill(pid, SIGTERM);
}

}  // namespace triax::pipeline
