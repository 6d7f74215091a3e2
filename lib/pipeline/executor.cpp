#include "pipeline/executor.hpp"

#include <chrono>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

#include "io/data_hash.hpp"
#include "io/text_file.hpp"
#include "pipeline/lock_file.hpp"
#include "pipeline/status.hpp"

namespace triax::pipeline {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

class Execution {
 public:
  Execution(const Plan& plan, const std::vector<std::string>& ids, const Store& store, std::string lock_path,
            ProgramIdentities& programs, Launcher& launcher, const ExecutionSettings& settings)
      : ids_(ids), plan_name_(plan.name), store_(store), lock_path_(std::move(lock_path)), programs_(programs), launcher_(launcher),
        settings_(settings) {
    for (const PlannedRun& run : plan.runs) runs_[run.id] = &run;
    for (const std::string& id : ids_) {
      const auto run = runs_.find(id);
      if (run == runs_.end()) throw std::invalid_argument("execute: no run " + id + " in " + plan.file);
      for (const std::string& input : run->second->inputs)
        if (phase_.count(input) == 0)
          throw std::invalid_argument("execute: " + id + " reads " + input + ", which is not run before it");
      phase_[id] = Phase::pending;
      programs_.of(run->second->program);  // every program found before anything runs
    }
    lock_ = read_lock_file(lock_path_);
    on_disk_ = lock_;
    // Entries of runs the pipeline no longer has are dropped.
    std::erase_if(lock_.runs, [&](const auto& entry) { return runs_.count(entry.first) == 0; });
  }

  ExecutionSummary run() {
    store_.remove_abandoned_runs();
    for (;;) {
      decide();
      if (running_.empty()) break;
      const std::optional<ProcessExit> exit = launcher_.wait();
      if (!exit) {
        stop();
        break;
      }
      finish(*exit);
    }
    save_lock();
    return summary_;
  }

 private:
  enum class Phase { pending, running, done, failed, blocked };

  struct Running {
    std::string id;
    RunKey key;
    std::string run_dir;
    std::string why;
    std::string tag;
    Clock::time_point started;
  };

  std::string next_tag() {
    char tag[48];
    std::snprintf(tag, sizeof tag, "[%zu/%zu]", ++decided_, ids_.size());
    return tag;
  }

  // One pass in plan order: inputs are decided before their readers, so a
  // run found fresh lets its readers be decided in the same pass.
  void decide() {
    for (const std::string& id : ids_) {
      if (phase_[id] != Phase::pending) continue;
      const PlannedRun& run = *runs_.at(id);
      std::vector<InputHash> inputs;
      std::string blocker;
      bool ready = true;
      for (const std::string& input : run.inputs) {
        const Phase p = phase_.at(input);
        if (p == Phase::failed || p == Phase::blocked) {
          blocker = "input " + input + (p == Phase::failed ? " failed" : " is blocked");
          break;
        }
        if (p != Phase::done) ready = false;
        if (ready) inputs.push_back({input, outputs_.at(input)});
      }
      if (!blocker.empty()) {
        phase_[id] = Phase::blocked;
        settings_.progress(next_tag() + " " + id + " blocked: " + blocker);
        summary_.runs.push_back({id, Outcome::blocked, "", blocker, "", 0.0});
        continue;
      }
      if (!ready) continue;
      const RunKey key = make_run_key(programs_.of(run.program).hash, run.config_yaml, std::move(inputs));
      // Two runs with one key (equal programs, configs and inputs): the
      // second waits for the first and is then fresh.
      if (running_keys_.count(key.key) != 0) continue;
      // A run waiting for a free job is assessed (its output hashed) once.
      auto assessed = waiting_for_job_.find(id);
      if (assessed == waiting_for_job_.end() || assessed->second.key != key)
        assessed = waiting_for_job_.insert_or_assign(id, assess_run(run, key, store_, lock_)).first;
      const RunStatus status = assessed->second;
      if (status.state == RunState::fresh) {
        phase_[id] = Phase::done;
        outputs_[id] = status.output_hash;
        record(run, key, status.output_hash);
        settings_.progress(next_tag() + " " + id + " fresh");
        summary_.runs.push_back({id, Outcome::fresh, key.key, "", store_.log_path(key.key), 0.0});
        continue;
      }
      if (launcher_.running() >= static_cast<std::size_t>(std::max(1, settings_.jobs))) continue;
      waiting_for_job_.erase(id);
      launch(run, key, describe(status));
    }
  }

  void launch(const PlannedRun& run, const RunKey& key, const std::string& why) {
    const std::string dir = store_.make_run_dir(key.key);
    std::vector<std::string> input_outputs;
    for (const InputHash& input : key.inputs) input_outputs.push_back(store_.output_path(outputs_key(input)));
    const bool resume = store_.take_checkpoint(key.key, dir);
    const Command command =
        prepare_stage_run(run, programs_.of(run.program).path, input_outputs, dir, settings_.threads_per_run, resume);
    const std::string tag = next_tag();
    settings_.progress(tag + " run " + run.id + " (" + run.program + "): " + why +
                       (resume ? "; resuming its checkpoint" : ""));
    const int handle = launcher_.start(command);
    running_[handle] = Running{run.id, key, dir, why, tag, Clock::now()};
    running_keys_.insert(key.key);
    phase_[run.id] = Phase::running;
  }

  // The store key under which an input's output lives.
  const std::string& outputs_key(const InputHash& input) const { return keys_.at(input.id); }

  void finish(const ProcessExit& exit) {
    const auto found = running_.find(exit.handle);
    if (found == running_.end()) return;
    const Running r = found->second;
    running_.erase(found);
    running_keys_.erase(r.key.key);
    std::erase_if(waiting_for_job_, [&](const auto& entry) { return entry.second.key.key == r.key.key; });
    const double seconds = std::chrono::duration<double>(Clock::now() - r.started).count();
    const StageEnd end = stage_end(exit, r.run_dir);
    if (end.made) {
      const std::string output = io::data_hash(r.run_dir + "/out.h5");
      store_.commit_run(r.run_dir, r.key.key, output);
      phase_[r.id] = Phase::done;
      outputs_[r.id] = output;
      record(*runs_.at(r.id), r.key, output);
      save_lock();
      settings_.progress(r.tag + " " + r.id + " ok " + seconds_text(seconds));
      summary_.runs.push_back({r.id, Outcome::ran, r.key.key, r.why, store_.log_path(r.key.key), seconds});
      return;
    }
    const std::string& how = end.how;
    // A stopped or killed run's checkpoint is kept for the next attempt.
    const bool kept = (stopping_ || may_resume_after(exit)) && store_.keep_checkpoint(r.run_dir, r.key.key);
    if (stopping_) {
      store_.discard_run(r.run_dir);
      phase_[r.id] = Phase::failed;
      summary_.runs.push_back({r.id, Outcome::interrupted, r.key.key, how, "", seconds, kept});
      return;
    }
    const std::string log = store_.keep_failure(r.run_dir, r.key.key);
    phase_[r.id] = Phase::failed;
    std::string text = r.tag + " " + r.id + " FAILED (" + how + ") after " + seconds_text(seconds) + ", log: " + log;
    if (kept) text += "; its checkpoint is kept: the next run resumes it";
    const std::string tail = log_tail(log, 10);
    if (!tail.empty()) text += "\n" + tail;
    settings_.progress(text);
    summary_.runs.push_back({r.id, Outcome::failed, r.key.key, how, log, seconds, kept});
  }

  // SIGINT or SIGTERM: stop the programs, wait for them, keep what finished
  // and leave the rest out of the store.
  void stop() {
    stopping_ = true;
    summary_.interrupted = true;
    settings_.progress("interrupted: stopping " + std::to_string(launcher_.running()) + " running program(s)");
    launcher_.stop_all();
    while (launcher_.running() > 0) {
      if (const std::optional<ProcessExit> exit = launcher_.wait())
        finish(*exit);
      else
        launcher_.stop_all();
    }
  }

  void record(const PlannedRun& run, const RunKey& key, const std::string& output) {
    keys_[run.id] = key.key;
    lock_.runs[run.id] = LockEntry{key.key, run.program, key.program_hash, key.config_hash, key.inputs, output};
    store_.link_name(plan_name_, run.id, key.key);
  }

  void save_lock() {
    if (lock_ == on_disk_) return;
    write_lock_file(lock_path_, lock_);
    on_disk_ = lock_;
  }

  const std::vector<std::string>& ids_;
  const std::string plan_name_;
  const Store& store_;
  const std::string lock_path_;
  ProgramIdentities& programs_;
  Launcher& launcher_;
  const ExecutionSettings& settings_;
  std::map<std::string, const PlannedRun*> runs_;
  std::map<std::string, Phase> phase_;
  std::map<std::string, std::string> outputs_;  // id -> output hash, for done runs
  std::map<std::string, std::string> keys_;     // id -> key, for done runs
  std::map<int, Running> running_;
  std::set<std::string> running_keys_;
  std::map<std::string, RunStatus> waiting_for_job_;
  LockFile lock_;
  LockFile on_disk_;
  std::size_t decided_ = 0;
  bool stopping_ = false;
  ExecutionSummary summary_;
};

}  // namespace

std::size_t ExecutionSummary::count(Outcome outcome) const { return ids(outcome).size(); }

std::vector<std::string> ExecutionSummary::ids(Outcome outcome) const {
  std::vector<std::string> found;
  for (const RunOutcome& run : runs)
    if (run.outcome == outcome) found.push_back(run.id);
  return found;
}

int threads_per_run(int jobs) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, jobs));
}

Command prepare_stage_run(const PlannedRun& run, const std::string& program_path,
                          const std::vector<std::string>& input_outputs, const std::string& run_dir, int threads,
                          bool resume) {
  io::write_text_atomically(run_dir + "/config.yaml", run.config_yaml);
  Command command{program_path, {"--config", "config.yaml"}, run_dir, run_dir + "/log.txt"};
  if (!run.inputs.empty()) {
    command.arguments.push_back("--in");
    for (const std::string& input : input_outputs) command.arguments.push_back(input);
  }
  for (const std::string& word :
       {std::string("--out"), std::string("out.h5"), std::string("--threads"), std::to_string(std::max(1, threads))})
    command.arguments.push_back(word);
  if (resume) command.arguments.push_back("--resume");
  return command;
}

bool may_resume_after(const ProcessExit& exit) {
  return exit.exit_code == kStoppedExitCode || exit.exit_code > 128;
}

StageEnd stage_end(const ProcessExit& exit, const std::string& run_dir) {
  std::error_code error;
  const bool wrote = fs::is_regular_file(run_dir + "/out.h5", error);
  if (exit.exit_code == 0 && wrote) return {true, ""};
  return {false, exit.exit_code == 0 ? "exit 0 without writing out.h5" : exit.how};
}

ExecutionSummary execute(const Plan& plan, const std::vector<std::string>& ids, const Store& store,
                         const std::string& lock_path, ProgramIdentities& programs, Launcher& launcher,
                         const ExecutionSettings& settings) {
  return Execution(plan, ids, store, lock_path, programs, launcher, settings).run();
}

std::string summary_text(const ExecutionSummary& summary) {
  std::string text = std::to_string(summary.count(Outcome::ran)) + " ran, " +
                     std::to_string(summary.count(Outcome::fresh)) + " fresh, " +
                     std::to_string(summary.count(Outcome::failed)) + " failed, " +
                     std::to_string(summary.count(Outcome::blocked)) + " blocked";
  if (summary.interrupted) text += ", " + std::to_string(summary.count(Outcome::interrupted)) + " interrupted";
  for (const RunOutcome& run : summary.runs) {
    if (run.outcome == Outcome::failed) text += "\n  failed: " + run.id + " (" + run.why + "), log: " + run.log;
    if (run.outcome == Outcome::blocked) text += "\n  blocked: " + run.id + " (" + run.why + ")";
    if (run.outcome == Outcome::interrupted)
      text += "\n  interrupted: " + run.id +
              (run.checkpoint_kept ? " (its checkpoint is kept: the next run resumes it)" : " (not kept)");
  }
  return text;
}

std::string log_tail(const std::string& path, std::size_t lines) {
  std::ifstream in(path);
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  std::string text;
  for (const std::string& line : last) text += (text.empty() ? "    | " : "\n    | ") + line;
  return text;
}

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f s", seconds);
  return buffer;
}

}  // namespace triax::pipeline
