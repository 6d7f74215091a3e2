#include "core/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace triax::core {
namespace {

void say(const char* text) { (void)!write(2, text, std::strlen(text)); }

// In the child between fork and exec: async-signal-safe calls only (the
// argument vector and the directory were made before the fork).
[[noreturn]] void exec_child(const ChildSetup& setup, char* const* argv, const char* role, pid_t parent, int in,
                             int out, int err) {
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  if (setup.parent_death_signal != 0) {
    prctl(PR_SET_PDEATHSIG, setup.parent_death_signal);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took effect
  }
  if (in < 0) in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (!setup.output_path.empty()) out = err = open(setup.output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (in < 0 || out < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0) _exit(127);
  if (!setup.working_directory.empty() && chdir(setup.working_directory.c_str()) != 0) {
    say("triax: cannot enter ");
    say(role);
    say("\n");
    _exit(127);
  }
  if (setup.search_path)
    execvp(argv[0], argv);
  else
    execv(setup.program.c_str(), argv);
  const char* reason = strerror(errno);
  say("triax: cannot execute the program: ");
  say(reason);
  say("\n");
  _exit(127);
}

void close_all(std::initializer_list<int> fds) {
  for (const int fd : fds)
    if (fd >= 0) ::close(fd);
}

}  // namespace

bool is_executable(const std::string& path) {
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

std::vector<std::string> path_directories() {
  const char* path = std::getenv("PATH");
  const std::string entries = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::vector<std::string> directories;
  std::size_t start = 0;
  while (start <= entries.size()) {
    const std::size_t end = std::min(entries.find(':', start), entries.size());
    directories.push_back(end > start ? entries.substr(start, end - start) : ".");
    start = end + 1;
  }
  return directories;
}

std::optional<std::string> find_on_path(const std::string& name) {
  for (const std::string& directory : path_directories()) {
    const std::string candidate = directory + "/" + name;
    if (is_executable(candidate)) return candidate;
  }
  return std::nullopt;
}

pid_t spawn(const ChildSetup& setup, int stdin_fd, int stdout_fd, int stderr_fd) {
  std::vector<std::string> words = {setup.program};
  words.insert(words.end(), setup.arguments.begin(), setup.arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = ::fork();
  if (pid == 0) exec_child(setup, argv.data(), setup.directory_role.c_str(), parent, stdin_fd, stdout_fd, stderr_fd);
  if (pid < 0) throw std::runtime_error("cannot start " + setup.program + ": fork: " + std::strerror(errno));
  return pid;
}

ChildExit child_exit(int status) {
  ChildExit exit;
  if (WIFSIGNALED(status)) {
    exit.exit_code = 128 + WTERMSIG(status);
    exit.how = "killed by signal " + std::to_string(WTERMSIG(status));
  } else {
    exit.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    exit.how = "exit " + std::to_string(exit.exit_code);
  }
  return exit;
}

ChildExit wait_for(pid_t pid, const std::string& program) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error("cannot wait for " + program + ": " + std::strerror(errno));
  return child_exit(status);
}

CapturedRun run_captured(const ChildSetup& setup, const std::string& input, bool merge_stderr,
                         std::size_t output_limit) {
  // Every descriptor is close-on-exec, so no other child inherits them.
  int in[2] = {-1, -1}, out[2] = {-1, -1}, err[2] = {-1, -1};
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 || (!merge_stderr && ::pipe2(err, O_CLOEXEC) != 0)) {
    const int error = errno;
    close_all({in[0], in[1], out[0], out[1], err[0], err[1]});
    throw std::runtime_error("cannot start " + setup.program + ": pipe: " + std::strerror(error));
  }
  pid_t pid = -1;
  try {
    pid = spawn(setup, in[0], out[1], merge_stderr ? out[1] : err[1]);
  } catch (...) {
    close_all({in[0], in[1], out[0], out[1], err[0], err[1]});
    throw;
  }
  close_all({in[0], out[1], err[1]});

  // The input is small (a job script); a child that exits without reading
  // it must not kill us with SIGPIPE.
  struct sigaction ignore {}, saved {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGPIPE, &ignore, &saved);
  std::size_t written = 0;
  while (written < input.size()) {
    const ssize_t n = ::write(in[1], input.data() + written, input.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<std::size_t>(n);
  }
  ::close(in[1]);
  sigaction(SIGPIPE, &saved, nullptr);

  CapturedRun run;
  pollfd fds[2] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}};
  std::string* sinks[2] = {&run.out, &run.err};
  int open_fds = merge_stderr ? 1 : 2;
  while (open_fds > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || fds[k].revents == 0) continue;
      char buffer[4096];
      const ssize_t n = ::read(fds[k].fd, buffer, sizeof buffer);
      if (n > 0) {
        const std::size_t room = output_limit - std::min(output_limit, sinks[k]->size());
        sinks[k]->append(buffer, std::min(room, static_cast<std::size_t>(n)));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  run.exit = wait_for(pid, setup.program);
  return run;
}

}  // namespace triax::core
