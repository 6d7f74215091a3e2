#include "pipeline/launcher.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>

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

// In the child between fork and exec: async-signal-safe calls only.
[[noreturn]] void exec_child(const Command& command, char* const* argv, pid_t runner) {
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != runner) _exit(127);  // the runner died before prctl took effect
  const int log = open(command.log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int null = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (log < 0 || null < 0 || dup2(null, 0) < 0 || dup2(log, 1) < 0 || dup2(log, 2) < 0) _exit(127);
  if (chdir(command.working_directory.c_str()) != 0) {
    const char message[] = "triax: cannot enter the run directory\n";
    (void)!write(2, message, sizeof message - 1);
    _exit(127);
  }
  execv(command.program.c_str(), argv);
  const char message[] = "triax: cannot execute the program: ";
  (void)!write(2, message, sizeof message - 1);
  const char* reason = strerror(errno);
  (void)!write(2, reason, strlen(reason));
  (void)!write(2, "\n", 1);
  _exit(127);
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
  std::vector<std::string> words = {command.program};
  words.insert(words.end(), command.arguments.begin(), command.arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const pid_t runner = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("cannot start " + command.program + ": fork: " + std::strerror(errno));
  if (pid == 0) exec_child(command, argv.data(), runner);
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
      ProcessExit exit{pid, 0, ""};
      if (WIFSIGNALED(status)) {
        exit.exit_code = 128 + WTERMSIG(status);
        exit.how = "killed by signal " + std::to_string(WTERMSIG(status));
      } else {
        exit.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
        exit.how = "exit " + std::to_string(exit.exit_code);
      }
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
