#include "pipeline/store_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <thread>

namespace triax::pipeline {
namespace {

int open_lock(const std::string& store_root) {
  std::error_code error;
  std::filesystem::create_directories(store_root, error);
  if (error) throw std::runtime_error(store_root + ": cannot create the store: " + error.message());
  const std::string path = store_root + "/lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  return fd;
}

// The pid the last exclusive holder wrote, or "unknown".
std::string holder_pid(int fd) {
  char pid[32] = "";
  const ssize_t got = ::pread(fd, pid, sizeof pid - 1, 0);
  std::string holder = got > 0 ? std::string(pid, static_cast<std::size_t>(got)) : "";
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
  return holder.empty() ? std::string("unknown") : holder;
}

[[noreturn]] void fail_to_lock(int fd, const std::string& store_root, int why) {
  ::close(fd);
  throw std::runtime_error(store_root + "/lock: cannot lock: " + std::strerror(why));
}

}  // namespace

StoreLock::StoreLock(const std::string& store_root) {
  fd_ = open_lock(store_root);
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    const int fd = fd_;
    fd_ = -1;
    if (why != EWOULDBLOCK) fail_to_lock(fd, store_root, why);
    // Held shared only (jobs of a SLURM submission): the pid in the file is
    // an earlier exclusive holder's, not theirs.
    if (::flock(fd, LOCK_SH | LOCK_NB) == 0) {
      ::close(fd);  // releases the probe
      throw StoreBusy("the store " + store_root +
                      " is in use by running triax jobs (`triax job`, a SLURM submission); wait for them "
                      "(`triax status`) or use --store");
    }
    const std::string holder = holder_pid(fd);
    ::close(fd);
    throw StoreBusy("the store " + store_root + " is in use by another triax (pid " + holder +
                    "); wait for it or use --store");
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    // The pid is only for the message; the lock itself holds.
  }
}

StoreLock::StoreLock(const std::string& store_root, SharedWait wait) {
  const int fd = open_lock(store_root);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::max(0.0, wait.seconds));
  for (;;) {
    if (::flock(fd, LOCK_SH | LOCK_NB) == 0) break;
    const int why = errno;
    if (why != EWOULDBLOCK && why != EINTR) fail_to_lock(fd, store_root, why);
    if (std::chrono::steady_clock::now() >= until) {
      const std::string holder = holder_pid(fd);
      ::close(fd);
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", wait.seconds);
      std::string message = "the store ";
      message += store_root;
      message += " has been in use by another triax (pid " + holder + ") for more than ";
      message += seconds;
      message += " s; gave up waiting for it";
      throw StoreBusy(message);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  fd_ = fd;
}

StoreLock::~StoreLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace triax::pipeline
