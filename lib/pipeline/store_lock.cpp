#include "pipeline/store_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace triax::pipeline {

StoreLock::StoreLock(const std::string& store_root) {
  std::error_code error;
  std::filesystem::create_directories(store_root, error);
  if (error) throw std::runtime_error(store_root + ": cannot create the store: " + error.message());
  const std::string path = store_root + "/lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int why = errno;
    char pid[32] = "";
    const ssize_t got = ::pread(fd_, pid, sizeof pid - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (why != EWOULDBLOCK) throw std::runtime_error(path + ": cannot lock: " + std::strerror(why));
    std::string holder = got > 0 ? std::string(pid, static_cast<std::size_t>(got)) : "";
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw StoreBusy("the store " + store_root + " is in use by another triax (pid " +
                    (holder.empty() ? std::string("unknown") : holder) + "); wait for it or use --store");
  }
  const std::string me = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    // The pid is only for the message; the lock itself holds.
  }
}

StoreLock::~StoreLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

}  // namespace triax::pipeline
