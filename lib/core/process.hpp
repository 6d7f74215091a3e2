#pragma once
// Starting other programs: the one fork/exec of the code base, and the one
// PATH search. The runner's stage launcher, the report's gnuplot and the
// SLURM client all start their children here.
#include <sys/types.h>

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace triax::core {

// A regular file this process may execute.
bool is_executable(const std::string& path);
// $PATH's directories in order, an empty entry as "." (POSIX); the POSIX
// default path when PATH is unset.
std::vector<std::string> path_directories();
// The first executable `directory/name` along path_directories().
std::optional<std::string> find_on_path(const std::string& name);

// What a child is given between fork and exec.
struct ChildSetup {
  std::string program;                 // a path; or, with search_path, a bare name
  std::vector<std::string> arguments;  // after argv[0]
  std::string working_directory;       // empty: the parent's
  bool search_path = false;            // look `program` up on PATH (execvp)
  // Sent to the child when the parent dies (PR_SET_PDEATHSIG), 0 for none.
  int parent_death_signal = 0;
  // Names the place in messages: "the run directory", "the figure directory".
  std::string directory_role = "the working directory";
  // When set, the child opens this file (created, truncated) for its stdout
  // and stderr in place of the descriptors given to spawn.
  std::string output_path;
};

// Forks a child with the default signal mask and stdin, stdout and stderr
// from the given descriptors (stdin_fd < 0: /dev/null), enters its
// directory and executes the program. A child that cannot enter the directory or execute the program
// says why on its stderr and exits 127. Returns the pid; std::runtime_error
// naming the program when fork fails. The descriptors stay the caller's.
pid_t spawn(const ChildSetup& setup, int stdin_fd, int stdout_fd, int stderr_fd);

// How a child ended, the shell's way: 128 + N when killed by signal N.
struct ChildExit {
  int exit_code = 0;
  std::string how;  // "exit 2", "killed by signal 9"
};
// Decodes a waitpid status.
ChildExit child_exit(int wait_status);
// Waits for the child (through EINTR).
ChildExit wait_for(pid_t pid, const std::string& program);

struct CapturedRun {
  ChildExit exit;
  std::string out;  // stdout, and stderr too when merged
  std::string err;
};
// Runs to the end: `input` on stdin (then end of file), stdout and stderr
// collected, each cut at output_limit bytes; merge_stderr puts both into
// `out` in the order they were written.
CapturedRun run_captured(const ChildSetup& setup, const std::string& input, bool merge_stderr,
                         std::size_t output_limit = std::numeric_limits<std::size_t>::max());

}  // namespace triax::core
