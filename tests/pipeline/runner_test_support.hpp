#pragma once
// What the runner tests share: a small plan of triax-fake-stage runs built
// as a struct, a store and lock file in a fresh directory, and helpers to
// run it and look at the store.
//
//   pack -> consolidate -> shear[p=100] -> fit
//                       -> shear[p=200] ->
//   other (independent)
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../io/test_support.hpp"
#include "pipeline/executor.hpp"
#include "pipeline/launcher.hpp"
#include "pipeline/lock_file.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/program_lookup.hpp"
#include "pipeline/status.hpp"
#include "pipeline/store.hpp"
#include "pipeline/store_lock.hpp"
#include "plan_test_support.hpp"  // contains()

#ifndef TRIAX_FAKE_STAGE
#error "TRIAX_FAKE_STAGE (the path of triax-fake-stage) must be defined by tests/CMakeLists.txt"
#endif

namespace triax::pipeline::testing {

namespace fs = std::filesystem;
using Ids = std::vector<std::string>;

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The fake stage's configuration.
inline std::string fake_config(double value, const std::string& extra = "") {
  std::ostringstream text;
  text << "fake:\n" << extra << "  value: " << value << "\n";
  return text.str();
}

class RunnerTest : public io::testing::FreshDirTest {
 protected:
  // Waits up to 5 s for `done` (a forked runner or job to reach a state).
  template <typename Condition>
  static bool eventually(Condition done) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
    while (std::chrono::steady_clock::now() < until) {
      if (done()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }
  void SetUp() override {
    FreshDirTest::SetUp();
    fs::create_directories(dir_ / "bin");
    fs::copy_file(TRIAX_FAKE_STAGE, dir_ / "bin" / "triax-fake-stage");
    plan_.file = file("chain.yaml");
    plan_.name = "chain";
    plan_.directory = dir_.string();
    plan_.golden_file = file("golden/chain.yaml");
    add("pack", "pack", 1, {});
    add("consolidate", "consolidate", 2, {"pack"});
    add("shear[p=100]", "shear", 3, {"consolidate"});
    add("shear[p=200]", "shear", 4, {"consolidate"});
    add("fit", "fit", 5, {"shear[p=100]", "shear[p=200]"});
    add("other", "other", 6, {});
  }

  void add(const std::string& id, const std::string& stage, double value, Ids inputs) {
    PlannedRun run;
    run.id = id;
    run.stage = stage;
    run.program = "triax-fake-stage";
    run.config_yaml = fake_config(value);
    run.inputs = std::move(inputs);
    run.where = {plan_.file, 1, 1};
    plan_.runs.push_back(run);
  }
  PlannedRun& planned(const std::string& id) {
    for (PlannedRun& run : plan_.runs)
      if (run.id == id) return run;
    throw std::out_of_range(id);
  }
  void set_config(const std::string& id, const std::string& yaml) { planned(id).config_yaml = yaml; }

  Ids all_ids() const {
    Ids ids;
    for (const PlannedRun& run : plan_.runs) ids.push_back(run.id);
    return ids;
  }
  std::string store_root() const { return (dir_ / "store").string(); }
  Store store() const { return Store(store_root()); }
  ProgramLookup lookup() const { return ProgramLookup({(dir_ / "bin").string()}); }
  std::string lock_path() const { return lock_path_for(plan_); }
  LockFile lock() const { return read_lock_file(lock_path()); }

  // One `triax run` of the targets (default: all) with -j jobs, its
  // progress lines kept in log_.
  ExecutionSummary run(int jobs = 1, const Ids& targets = {}) {
    const Ids ids = runs_for_targets(plan_, targets);
    const Store s = store();
    const StoreLock held(s.root());
    ProgramIdentities programs(lookup());
    ProcessLauncher launcher;
    ExecutionSettings settings;
    settings.jobs = jobs;
    settings.progress = [&](const std::string& line) { log_ += line + "\n"; };
    log_.clear();
    return execute(plan_, ids, s, lock_path(), programs, launcher, settings);
  }

  std::vector<RunStatus> statuses() const {
    ProgramIdentities programs(lookup());
    return survey(plan_, all_ids(), store(), lock(), programs);
  }
  std::string status_of(const std::string& id) const {
    for (const RunStatus& s : statuses())
      if (s.id == id) return describe(s);
    return "(no such run)";
  }

  // The store entry of a run that finished, by the lock file.
  std::string key_of(const std::string& id) const { return lock().runs.at(id).key; }
  std::string output_of(const std::string& id) const { return store().output_path(key_of(id)); }

  std::vector<std::string> dir_entries(const std::string& sub) const {
    std::vector<std::string> names;
    std::error_code error;
    if (!fs::is_directory(store_root() + "/" + sub, error)) return names;
    for (const auto& entry : fs::directory_iterator(store_root() + "/" + sub))
      names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  Plan plan_;
  std::string log_;
};

}  // namespace triax::pipeline::testing
