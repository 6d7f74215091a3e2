#pragma once
// The content-addressed store of stage runs (README "The pipeline"):
//   STORE/runs/KEY/      one finished run: out.h5 (the program's --out), the
//                        sidecar files the program wrote beside it,
//                        config.yaml (its --config), log.txt (its stdout and
//                        stderr), output.hash (out.h5's hash when it finished)
//   STORE/tmp/KEY.PID/   a run in progress; renamed to runs/KEY only when the
//                        program exited 0 with out.h5 in place
//   STORE/failed/KEY/    the last failed attempt at KEY (its log.txt)
//   STORE/resume/KEY/    out.checkpoint.h5 of a stopped or killed run of
//                        KEY, which the next attempt at KEY resumes
//                        (the program's --resume), and
//                        log.earlier-attempts.txt, the stopped attempts'
//                        logs, which the resumed run keeps beside its own
//   STORE/by-name/PLAN/ID -> ../../runs/KEY   human-friendly names
//   STORE/lock           held by the runner that writes (store_lock.hpp)
// Nothing under runs/ is ever half-written: an entry appears by one rename.
#include <optional>
#include <string>

namespace triax::pipeline {

class Store {
 public:
  // The directory need not exist yet; it is created by the first write.
  explicit Store(const std::string& root);

  const std::string& root() const { return root_; }
  std::string entry_dir(const std::string& key) const;
  std::string output_path(const std::string& key) const;  // runs/KEY/out.h5
  std::string config_path(const std::string& key) const;  // runs/KEY/config.yaml
  std::string log_path(const std::string& key) const;     // runs/KEY/log.txt

  bool has_output(const std::string& key) const;
  // output.hash of the entry, if it has one.
  std::optional<std::string> recorded_output_hash(const std::string& key) const;
  // The configuration the entry was run with, if it is in the store.
  std::optional<std::string> recorded_config(const std::string& key) const;
  // The log of the last failed attempt at KEY, if there is one.
  std::optional<std::string> failure_log(const std::string& key) const;

  // A fresh, empty STORE/tmp/KEY.PID for a run to execute in.
  std::string make_run_dir(const std::string& key) const;
  // Records output.hash in run_dir and moves it to runs/KEY, replacing a
  // previous (corrupted or incomplete) entry; forgets KEY's failure.
  void commit_run(const std::string& run_dir, const std::string& key, const std::string& output_hash) const;
  // Moves a failed run_dir to failed/KEY (replacing an older failure) and
  // returns its log's path.
  std::string keep_failure(const std::string& run_dir, const std::string& key) const;
  void discard_run(const std::string& run_dir) const;
  // Removes everything under tmp/: runs that a killed runner left, keeping
  // their checkpoints as keep_checkpoint does. Call only with the store
  // lock held.
  void remove_abandoned_runs() const;

  // Moves run_dir's checkpoint (the stage's OUT.checkpoint.h5 beside
  // out.h5) to resume/KEY, replacing an older one; false if it has none.
  bool keep_checkpoint(const std::string& run_dir, const std::string& key) const;
  // Moves resume/KEY's checkpoint into run_dir (made by make_run_dir), for
  // the program to continue from; false if there is none.
  bool take_checkpoint(const std::string& key, const std::string& run_dir) const;
  bool has_checkpoint(const std::string& key) const;

  // by-name/PLAN/ID -> ../../runs/KEY, replaced atomically if it points
  // elsewhere.
  void link_name(const std::string& plan_name, const std::string& run_id, const std::string& key) const;
  std::string named_path(const std::string& plan_name, const std::string& run_id) const;

 private:
  std::string root_;
};

// $TRIAX_STORE if set and not empty, else ./.triax; made absolute.
std::string default_store_root();

}  // namespace triax::pipeline
