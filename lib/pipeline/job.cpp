#include "pipeline/job.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

#include "core/input_error.hpp"
#include "io/data_hash.hpp"
#include "pipeline/executor.hpp"
#include "pipeline/launcher.hpp"
#include "pipeline/lock_file.hpp"
#include "pipeline/status.hpp"
#include "pipeline/store.hpp"
#include "pipeline/store_lock.hpp"

namespace triax::pipeline {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// STORE/tmp/KEY.lock, held exclusively by the one job that runs KEY: two
// runs with one key (or a requeued job beside its late predecessor) never
// share a run directory, and the holder may remove what killed attempts at
// KEY left in tmp/. Unlinked by its holder when done; a waiter that finds
// it unlinked under it takes the new one.
class KeyLock {
 public:
  KeyLock(const Store& store, const std::string& key) : path_(store.root() + "/tmp/" + key + ".lock") {
    std::error_code error;
    fs::create_directories(store.root() + "/tmp", error);
    if (error) throw std::runtime_error(store.root() + "/tmp: cannot create: " + error.message());
    for (;;) {
      fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
      if (fd_ < 0) throw std::runtime_error(path_ + ": cannot open: " + std::strerror(errno));
      while (::flock(fd_, LOCK_EX) != 0) {
        if (errno != EINTR) {
          const int why = errno;
          ::close(fd_);
          throw std::runtime_error(path_ + ": cannot lock: " + std::strerror(why));
        }
      }
      struct stat held {}, named {};
      if (::fstat(fd_, &held) == 0 && ::stat(path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
          held.st_dev == named.st_dev)
        return;
      ::close(fd_);  // its holder unlinked it while we waited
    }
  }
  ~KeyLock() {
    ::unlink(path_.c_str());
    ::close(fd_);
  }
  KeyLock(const KeyLock&) = delete;
  KeyLock& operator=(const KeyLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

// What killed attempts at KEY left: tmp/KEY and tmp/KEY.* but the key lock.
void remove_leftovers(const Store& store, const std::string& key, std::ostream& log) {
  std::error_code error;
  const fs::path tmp = store.root() + "/tmp";
  if (!fs::is_directory(tmp, error)) return;
  for (const fs::directory_entry& entry : fs::directory_iterator(tmp)) {
    const std::string name = entry.path().filename().string();
    if (name != key && (name.rfind(key + ".", 0) != 0 || name == key + ".lock")) continue;
    log << "removing " << entry.path().string() << ", left by an earlier attempt" << std::endl;
    if (store.keep_checkpoint(entry.path().string(), key)) log << "  (keeping its checkpoint, to resume)" << std::endl;
    store.discard_run(entry.path().string());
  }
}

int job_threads() {
  const char* cpus = std::getenv("SLURM_CPUS_PER_TASK");
  if (cpus != nullptr && *cpus != '\0') {
    char* end = nullptr;
    const long n = std::strtol(cpus, &end, 10);
    if (end != cpus && *end == '\0' && n > 0 && n < 1 << 20) return static_cast<int>(n);
  }
  return threads_per_run(1);
}

class Job {
 public:
  Job(const Plan& plan, const Workspace& workspace, const std::string& run_id, std::ostream& log,
      const JobSettings& settings)
      : plan_(plan), store_(workspace.store_root), programs_(workspace.programs), run_id_(run_id), log_(log),
        settings_(settings) {}

  int run() {
    const auto planned = std::find_if(plan_.runs.begin(), plan_.runs.end(),
                                      [&](const PlannedRun& r) { return r.id == run_id_; });
    if (planned == plan_.runs.end()) throw InputError("no run " + run_id_ + " in " + plan_.file);
    const PlannedRun& run = *planned;
    const std::string tag = "[job " + plan_.name + ":" + run_id_ + "]";
    const StoreLock shared(store_.root(), SharedWait{settings_.lock_timeout_seconds});
    const std::string lock_path = lock_path_for(plan_);

    // The key from the inputs' published outputs, as `triax run` computes it.
    const std::vector<RunStatus> statuses =
        survey(plan_, runs_for_targets(plan_, {run_id_}), store_, read_lock_file(lock_path), programs_);
    std::map<std::string, const RunStatus*> by_id;
    for (const RunStatus& s : statuses) by_id[s.id] = &s;
    for (const std::string& input : run.inputs) {
      const RunStatus& s = *by_id.at(input);
      if (s.state != RunState::fresh) {
        log_ << tag << " input " << input << " is not in the store (" << describe(s) << "); not run" << std::endl;
        return 1;
      }
    }
    RunStatus status = *by_id.at(run_id_);
    const RunKey key = status.key;
    if (status.state == RunState::fresh) return fresh(run, key, status.output_hash, lock_path, tag);

    const KeyLock key_lock(store_, key.key);
    // Another job may have made it while we waited for the key.
    status = assess_run(run, key, store_, read_lock_file(lock_path));
    if (status.state == RunState::fresh) return fresh(run, key, status.output_hash, lock_path, tag);
    const std::string why = describe(status);

    ProcessLauncher launcher;  // SIGTERM and SIGINT are taken by wait() from here on
    remove_leftovers(store_, key.key, log_);
    std::vector<std::string> input_outputs;
    for (const InputHash& input : key.inputs) input_outputs.push_back(store_.output_path(by_id.at(input.id)->key.key));
    const std::string dir = store_.make_run_dir(key.key);
    const bool resume = store_.take_checkpoint(key.key, dir);
    const Command command =
        prepare_stage_run(run, programs_.of(run.program).path, input_outputs, dir, job_threads(), resume);
    log_ << tag << " run " << run_id_ << " (" << run.program << ", key " << key.key << ", --threads " << job_threads()
         << "): " << why << (resume ? "; resuming its checkpoint" : "") << std::endl;
    const Clock::time_point started = Clock::now();
    launcher.start(command);
    std::optional<ProcessExit> exit = launcher.wait();
    if (!exit) {
      log_ << tag << " stopped by a signal: stopping the program; only its checkpoint is kept" << std::endl;
      launcher.stop_all();
      while (launcher.running() > 0)
        if (!launcher.wait()) launcher.stop_all();
      if (store_.keep_checkpoint(dir, key.key))
        log_ << tag << " its checkpoint is kept: the next job of this run resumes it" << std::endl;
      store_.discard_run(dir);
      return 143;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    const StageEnd end = stage_end(*exit, dir);
    if (!end.made) {
      const bool kept = may_resume_after(*exit) && store_.keep_checkpoint(dir, key.key);
      const std::string failure = store_.keep_failure(dir, key.key);
      log_ << tag << " " << run_id_ << " FAILED (" << end.how << ") after " << seconds_text(seconds)
           << ", log: " << failure << (kept ? "; its checkpoint is kept: the next job resumes it" : "") << std::endl;
      const std::string tail = log_tail(failure, 10);
      if (!tail.empty()) log_ << tail << std::endl;
      return 1;
    }
    const std::string output = io::data_hash(dir + "/out.h5");
    store_.commit_run(dir, key.key, output);
    record(run, key, output, lock_path);
    log_ << tag << " " << run_id_ << " ok " << seconds_text(seconds) << ", log: " << store_.log_path(key.key)
         << std::endl;
    return 0;
  }

 private:
  int fresh(const PlannedRun& run, const RunKey& key, const std::string& output, const std::string& lock_path,
            const std::string& tag) {
    record(run, key, output, lock_path);
    log_ << tag << " " << run_id_ << " fresh (key " << key.key << "): nothing to run" << std::endl;
    return 0;
  }

  void record(const PlannedRun& run, const RunKey& key, const std::string& output, const std::string& lock_path) {
    record_lock_entry(lock_path, run.id,
                      LockEntry{key.key, run.program, key.program_hash, key.config_hash, key.inputs, output});
    store_.link_name(plan_.name, run.id, key.key);
  }

  const Plan& plan_;
  const Store store_;
  ProgramIdentities programs_;
  const std::string run_id_;
  std::ostream& log_;
  const JobSettings settings_;
};

}  // namespace

int run_job(const Plan& plan, const Workspace& workspace, const std::string& run_id, std::ostream& log,
            const JobSettings& settings) {
  try {
    return Job(plan, workspace, run_id, log, settings).run();
  } catch (const StoreBusy& busy) {
    log << "triax job: " << busy.what() << std::endl;
    return 1;
  } catch (const InputError& error) {
    log << "triax job: " << error.what() << std::endl;
    return 2;
  } catch (const std::exception& error) {
    log << "triax job: " << error.what() << std::endl;
    return 1;
  }
}

int run_job(const Plan& plan, const Workspace& workspace, const std::string& run_id, std::ostream& log) {
  return run_job(plan, workspace, run_id, log, JobSettings{});
}

}  // namespace triax::pipeline
