#pragma once
// One writer per store: `triax run` and `triax bless` hold an exclusive
// flock on STORE/lock for as long as they run. The lock dies with its
// process (even a SIGKILLed one), and it is not inherited by the stage
// programs (close-on-exec), so a killed runner never leaves the store
// locked.
#include <stdexcept>
#include <string>

namespace triax::pipeline {

// Another process holds the lock. The message names the store and that
// process: "the store DIR is in use by another triax (pid N); wait for it
// or use --store".
class StoreBusy : public std::runtime_error {
 public:
  explicit StoreBusy(const std::string& message) : std::runtime_error(message) {}
};

class StoreLock {
 public:
  // Takes the lock without waiting (creating the store directory if
  // needed), or throws StoreBusy.
  explicit StoreLock(const std::string& store_root);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace triax::pipeline
