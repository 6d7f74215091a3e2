#pragma once
// One writer per store: `triax run` and `triax bless` hold an exclusive
// flock on STORE/lock for as long as they run. The jobs of a SLURM
// submission (`triax job`, job.hpp) hold it shared: any number of them at
// once, never beside an exclusive holder. The lock dies with its process
// (even a SIGKILLed one), and it is not inherited by the stage programs
// (close-on-exec), so a killed runner never leaves the store locked.
#include <stdexcept>
#include <string>

namespace triax::pipeline {

// Another process holds the lock. The message names the store and that
// process: "the store DIR is in use by another triax (pid N); wait for it
// or use --store", or, when only jobs hold it shared, "the store DIR is in
// use by running triax jobs; ...".
class StoreBusy : public std::runtime_error {
 public:
  explicit StoreBusy(const std::string& message) : std::runtime_error(message) {}
};

// How long a shared taker waits for an exclusive holder.
struct SharedWait {
  double seconds = 60.0;
};

class StoreLock {
 public:
  // Takes the lock exclusively without waiting (creating the store
  // directory if needed), or throws StoreBusy. Writes this process's pid
  // into STORE/lock for the message of whoever finds the store busy (only
  // an exclusive holder does: the pid there is meaningful only while the
  // lock cannot be had shared).
  explicit StoreLock(const std::string& store_root);
  // Takes the lock shared, polling for up to wait.seconds while another
  // process holds it exclusively; then StoreBusy "the store DIR has been in
  // use by another triax (pid N) for more than S s; gave up".
  StoreLock(const std::string& store_root, SharedWait wait);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace triax::pipeline
