// `triax run` on a plan of fake stages: what runs, what is kept, what is
// reused (issue 5, "Hashing, the store and reruns").
#include <gtest/gtest.h>

#include <fstream>

#include "io/artifact_file.hpp"
#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

class ExecutorTest : public RunnerTest {};

// A launcher without processes: each command "runs" until wait() takes it,
// oldest first, and writes an out.h5 naming its arguments.
class FakeLauncher : public Launcher {
 public:
  int start(const Command& command) override {
    commands.push_back(command);
    configs.push_back(testing::read_text(command.working_directory + "/config.yaml"));
    running_.push_back(static_cast<int>(commands.size()) - 1);
    most_at_once = std::max(most_at_once, running_.size());
    return running_.back();
  }
  std::optional<ProcessExit> wait() override {
    const int handle = running_.front();
    running_.erase(running_.begin());
    std::string text;
    for (const std::string& word : commands[handle].arguments) text += word + " ";
    std::ofstream(commands[handle].working_directory + "/out.h5") << text;
    return ProcessExit{handle, 0, "exit 0"};
  }
  void stop_all() override {}
  std::size_t running() const override { return running_.size(); }

  std::vector<Command> commands;
  std::vector<std::string> configs;  // what each was given with --config
  std::size_t most_at_once = 0;

 private:
  std::vector<int> running_;
};

TEST_F(ExecutorTest, FirstRunRunsEverythingInPlanOrderAndSecondRunsNothing) {
  const ExecutionSummary first = run();
  EXPECT_EQ(first.ids(Outcome::ran), all_ids()) << log_;
  EXPECT_TRUE(contains(log_, "[1/6] run pack (triax-fake-stage): missing")) << log_;
  EXPECT_TRUE(contains(log_, "[6/6] other ok ")) << log_;
  // fit = 5 + (3 + 2 + 1) + (4 + 2 + 1): every input's value reaches it.
  EXPECT_EQ(io::read_double_attribute(output_of("fit"), "/", "value"), 18.0);

  const ExecutionSummary second = run();
  EXPECT_EQ(second.count(Outcome::ran), 0u) << log_;
  EXPECT_EQ(second.ids(Outcome::fresh), all_ids());
  EXPECT_TRUE(contains(log_, "[3/6] shear[p=100] fresh")) << log_;
  EXPECT_EQ(summary_text(second), "0 ran, 6 fresh, 0 failed, 0 blocked");
}

TEST_F(ExecutorTest, IndependentRunsStartTogetherUpToTheJobLimitWithInputsInOrder) {
  FakeLauncher launcher;
  ProgramIdentities programs(lookup());
  ExecutionSettings settings;
  settings.jobs = 2;
  settings.threads_per_run = 3;
  const Store s = store();
  const ExecutionSummary summary = execute(plan_, all_ids(), s, lock_path(), programs, launcher, settings);
  EXPECT_EQ(summary.count(Outcome::ran), 6u);
  EXPECT_EQ(launcher.most_at_once, 2u);
  ASSERT_EQ(launcher.commands.size(), 6u);
  // pack and other first (both ready), then consolidate, then both shears at once, then fit.
  EXPECT_EQ(launcher.configs[1], planned("other").config_yaml);
  EXPECT_EQ(launcher.configs[3], planned("shear[p=100]").config_yaml);
  EXPECT_EQ(launcher.configs[4], planned("shear[p=200]").config_yaml);
  const Command& fit = launcher.commands[5];
  EXPECT_EQ(fit.program, (dir_ / "bin" / "triax-fake-stage").string());
  EXPECT_EQ(fit.arguments, (Ids{"--config", "config.yaml", "--in", output_of("shear[p=100]"), output_of("shear[p=200]"),
                                "--out", "out.h5", "--threads", "3"}));
  EXPECT_EQ(fit.log_path, fit.working_directory + "/log.txt");
}

TEST_F(ExecutorTest, StoreEntriesHoldTheOutputItsSidecarsConfigLogAndHashAndAreNamed) {
  run();
  const Store s = store();
  const std::string key = key_of("shear[p=100]");
  for (const char* name : {"out.h5", "out.run.yaml", "config.yaml", "log.txt", "output.hash"})
    EXPECT_TRUE(fs::exists(s.entry_dir(key) + "/" + name)) << name;
  EXPECT_EQ(testing::read_text(s.config_path(key)), planned("shear[p=100]").config_yaml);
  EXPECT_TRUE(contains(testing::read_text(s.log_path(key)), "triax-fake-stage: value 3, 1 input(s)"));
  EXPECT_EQ(*s.recorded_output_hash(key), lock().runs.at("shear[p=100]").output);
  // by-name/PLAN/ID is a relative link into runs/.
  const std::string named = s.named_path("chain", "shear[p=100]");
  EXPECT_EQ(fs::read_symlink(named).string(), "../../runs/" + key);
  EXPECT_TRUE(fs::exists(named + "/out.h5"));
  EXPECT_EQ(dir_entries("tmp"), Ids{});
}

TEST_F(ExecutorTest, LockFileRecordsEveryRunSortedByIdWithItsInputsOutputs) {
  run();
  const LockFile l = lock();
  ASSERT_EQ(l.runs.size(), 6u);
  const LockEntry& fit = l.runs.at("fit");
  EXPECT_EQ(fit.program, "triax-fake-stage");
  ASSERT_EQ(fit.inputs.size(), 2u);
  EXPECT_EQ(fit.inputs[0], (InputHash{"shear[p=100]", l.runs.at("shear[p=100]").output}));
  EXPECT_EQ(fit.inputs[1].id, "shear[p=200]");
  const std::string text = testing::read_text(lock_path());
  EXPECT_LT(text.find("consolidate:"), text.find("fit:"));
  EXPECT_LT(text.find("fit:"), text.find("other:"));
  EXPECT_LT(text.find("other:"), text.find("pack:"));
  // Rewriting what was read gives the same bytes.
  EXPECT_EQ(lock_file_text(l), text);
}

TEST_F(ExecutorTest, ChangingOneParameterRerunsExactlyThatRunAndItsDependents) {
  run();
  set_config("shear[p=100]", testing::fake_config(3.5));
  const ExecutionSummary summary = run();
  EXPECT_EQ(summary.ids(Outcome::ran), (Ids{"shear[p=100]", "fit"})) << log_;
  EXPECT_TRUE(contains(log_, "run shear[p=100] (triax-fake-stage): stale: config changed (fake.value: 3 -> 3.5)"))
      << log_;
  EXPECT_TRUE(contains(log_, "run fit (triax-fake-stage): stale: input shear[p=100] changed")) << log_;
  EXPECT_EQ(io::read_double_attribute(output_of("fit"), "/", "value"), 18.5);
}

TEST_F(ExecutorTest, DeletingOneOutputRerunsOnlyWhatMadeIt) {
  run();
  fs::remove_all(store().entry_dir(key_of("consolidate")));
  EXPECT_EQ(status_of("consolidate"), "missing: not in the store " + store_root());
  EXPECT_EQ(status_of("shear[p=100]"), "waits for consolidate");
  const ExecutionSummary summary = run();
  // The rerun gives the same bytes, so its readers stay fresh.
  EXPECT_EQ(summary.ids(Outcome::ran), Ids{"consolidate"}) << log_;
  EXPECT_EQ(summary.count(Outcome::fresh), 5u);
}

TEST_F(ExecutorTest, ARerunWithTheSameOutputLeavesDependentsFresh) {
  run();
  // fake.comment changes the key but not the artifact's bytes.
  set_config("consolidate", testing::fake_config(2, "  comment: reworded\n"));
  const ExecutionSummary summary = run();
  EXPECT_EQ(summary.ids(Outcome::ran), Ids{"consolidate"}) << log_;
  EXPECT_TRUE(contains(log_, "config changed (fake.comment: (none) -> reworded)")) << log_;
  // other is decided in the first pass, beside consolidate; the rest once it is done.
  EXPECT_EQ(summary.ids(Outcome::fresh), (Ids{"pack", "other", "shear[p=100]", "shear[p=200]", "fit"}));
}

TEST_F(ExecutorTest, ACorruptedArtifactIsDetectedByItsHashAndRerun) {
  run();
  const std::string out = output_of("shear[p=200]");
  {
    std::fstream f(out, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(-1, std::ios::end);
    const char last = static_cast<char>(f.get());
    f.seekp(-1, std::ios::end);
    f.put(static_cast<char>(last ^ 0x01));
  }
  EXPECT_EQ(status_of("shear[p=200]"), "corrupted: output hash differs from the lock file");
  const ExecutionSummary summary = run();
  EXPECT_EQ(summary.ids(Outcome::ran), Ids{"shear[p=200]"}) << log_;
  EXPECT_TRUE(contains(log_, "run shear[p=200] (triax-fake-stage): corrupted: output hash differs from the lock file"));
  EXPECT_EQ(status_of("shear[p=200]"), "fresh");
  EXPECT_EQ(status_of("fit"), "fresh");
}

TEST_F(ExecutorTest, AFailedRunBlocksItsDependentsButNotTheRest) {
  set_config("shear[p=100]", testing::fake_config(3, "  fail: true\n"));
  const ExecutionSummary summary = run();
  EXPECT_EQ(summary.ids(Outcome::failed), Ids{"shear[p=100]"});
  EXPECT_EQ(summary.ids(Outcome::blocked), Ids{"fit"});
  EXPECT_EQ(summary.ids(Outcome::ran), (Ids{"pack", "consolidate", "shear[p=200]", "other"}));
  ASSERT_EQ(summary.runs.size(), 6u);
  const RunOutcome& failed = summary.runs[2];
  EXPECT_EQ(failed.why, "exit 2");
  EXPECT_TRUE(contains(testing::read_text(failed.log), "failing on purpose"));
  const std::string text = summary_text(summary);
  EXPECT_TRUE(contains(text, "4 ran, 0 fresh, 1 failed, 1 blocked")) << text;
  EXPECT_TRUE(contains(text, "failed: shear[p=100] (exit 2), log: " + failed.log)) << text;
  EXPECT_TRUE(contains(text, "blocked: fit (input shear[p=100] failed)")) << text;
  // The progress line shows the log's last lines.
  EXPECT_TRUE(contains(log_, "shear[p=100] FAILED (exit 2)")) << log_;
  EXPECT_TRUE(contains(log_, "    | triax-fake-stage: error: fake.fail is true: failing on purpose")) << log_;
  EXPECT_FALSE(contains(log_, "progress line 2\n")) << log_;  // only the last 10 lines
  EXPECT_EQ(status_of("shear[p=100]"), "failed (log: " + failed.log + ")");
  EXPECT_EQ(lock().runs.count("shear[p=100]"), 0u);

  set_config("shear[p=100]", testing::fake_config(3));
  const ExecutionSummary fixed = run();
  EXPECT_EQ(fixed.ids(Outcome::ran), (Ids{"shear[p=100]", "fit"})) << log_;
}

TEST_F(ExecutorTest, ParallelRunsGiveTheSameLockFileAsOneAtATime) {
  run(1);
  const std::string one = testing::read_text(lock_path());
  fs::remove_all(store_root());
  fs::remove(lock_path());
  const ExecutionSummary parallel = run(3);
  EXPECT_EQ(parallel.count(Outcome::ran), 6u) << log_;
  EXPECT_EQ(testing::read_text(lock_path()), one);
}

TEST_F(ExecutorTest, RunsOfTheTargetsOnlyAndEntriesOfOtherRunsAreKept) {
  run();
  set_config("other", testing::fake_config(7));
  set_config("pack", testing::fake_config(1.5));
  const ExecutionSummary summary = run(1, {"other"});
  EXPECT_EQ(summary.ids(Outcome::ran), Ids{"other"});
  EXPECT_EQ(lock().runs.size(), 6u);
  EXPECT_EQ(status_of("pack"), "stale: config changed (fake.value: 1 -> 1.5)");
}

TEST_F(ExecutorTest, LockEntriesOfRunsThePlanNoLongerHasAreDropped) {
  run();
  plan_.runs.pop_back();  // "other"
  run();
  EXPECT_EQ(lock().runs.count("other"), 0u);
  EXPECT_EQ(lock().runs.size(), 5u);
}

TEST_F(ExecutorTest, SwitchingBackToAConfigurationStillInTheStoreRunsNothing) {
  run();
  set_config("other", testing::fake_config(7));
  run();
  set_config("other", testing::fake_config(6));
  const ExecutionSummary summary = run();
  EXPECT_EQ(summary.count(Outcome::ran), 0u) << log_;
  EXPECT_EQ(io::read_double_attribute(output_of("other"), "/", "value"), 6.0);
}

TEST_F(ExecutorTest, AProgramThatExitsZeroWithoutItsOutputFails) {
  const fs::path script = dir_ / "bin" / "triax-silent";
  std::ofstream(script) << "#!/bin/sh\necho nothing to do\nexit 0\n";
  fs::permissions(script, fs::perms::owner_all);
  plan_.runs.resize(1);
  plan_.runs[0].program = "triax-silent";
  const ExecutionSummary summary = run();
  ASSERT_EQ(summary.ids(Outcome::failed), Ids{"pack"}) << log_;
  EXPECT_EQ(summary.runs[0].why, "exit 0 without writing out.h5");
  EXPECT_EQ(dir_entries("runs"), Ids{});
}

TEST_F(ExecutorTest, AMissingProgramIsReportedBeforeAnythingRuns) {
  planned("fit").program = "triax-nowhere";
  const std::string message = io::testing::error_of([&] { run(); });
  EXPECT_TRUE(contains(message, "program triax-nowhere not found (looked in " + (dir_ / "bin").string() + ")"))
      << message;
  EXPECT_EQ(dir_entries("runs"), Ids{});
}

}  // namespace
}  // namespace triax::pipeline::testing
