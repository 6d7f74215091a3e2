// A runner that is killed or stopped keeps every finished run and leaves
// nothing half-written in the store; two runners never share one store.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <sstream>
#include <thread>

#include "io/data_hash.hpp"
#include "pipeline/commands.hpp"
#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

using Clock = std::chrono::steady_clock;

class InterruptTest : public RunnerTest {
 protected:
  // Starts `run_pipeline` in a child process (a runner of its own) and
  // returns its pid.
  // own_group: in a process group of its own, as a shell job is.
  pid_t start_runner(bool own_group = false) {
    const pid_t pid = fork();
    if (pid == 0) {
      if (own_group) setpgid(0, 0);
      std::ostringstream log;
      int code = 1;
      try {
        code = run_pipeline(plan_, Workspace{store_root(), lookup()}, 1, {}, log);
      } catch (...) {
      }
      _exit(code);
    }
    return pid;
  }
  // consolidate sleeps: a runner is caught while it runs.
  void make_consolidate_slow() { set_config("consolidate", testing::fake_config(2, "  sleep_seconds: 30\n")); }
  // The step in the checkpoint of the run in tmp/, 0 if none yet.
  long checkpoint_step() {
    const std::vector<std::string> running = dir_entries("tmp");
    if (running.size() != 1) return 0;
    const std::string text = testing::read_text(store_root() + "/tmp/" + running[0] + "/out.checkpoint.h5");
    return text.rfind("step ", 0) == 0 ? std::stol(text.substr(5)) : 0;
  }
  // consolidate's program has started (its first log line is out).
  bool consolidate_running() {
    const std::vector<std::string> running = dir_entries("tmp");
    return running.size() == 1 &&
           contains(testing::read_text(store_root() + "/tmp/" + running[0] + "/log.txt"), "triax-fake-stage: value 2");
  }
};

TEST_F(InterruptTest, AKilledRunnerKeepsEveryFinishedRunAndTheNextRunRedoesOnlyTheRest) {
  make_consolidate_slow();
  const pid_t runner = start_runner();
  ASSERT_TRUE(eventually([&] { return consolidate_running(); }));
  kill(runner, SIGKILL);
  int status = 0;
  waitpid(runner, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));

  // pack finished and is recorded; nothing of consolidate is in runs/.
  EXPECT_EQ(lock().runs.size(), 1u);
  EXPECT_EQ(dir_entries("runs"), Ids{key_of("pack")});
  // The stage program died with its runner (PR_SET_PDEATHSIG): the store is free.
  set_config("consolidate", testing::fake_config(2));
  const ExecutionSummary rerun = run();
  EXPECT_EQ(rerun.ids(Outcome::fresh), Ids{"pack"}) << log_;
  EXPECT_EQ(rerun.count(Outcome::ran), 5u);
  EXPECT_EQ(dir_entries("tmp"), Ids{});  // the killed run's directory is gone
}

TEST_F(InterruptTest, SigtermStopsTheRunningProgramsKeepsNothingOfThemAndExits130) {
  make_consolidate_slow();
  const pid_t runner = start_runner();
  ASSERT_TRUE(eventually([&] { return consolidate_running(); }));
  const auto sent = Clock::now();
  kill(runner, SIGTERM);
  int status = 0;
  waitpid(runner, &status, 0);
  EXPECT_LT(Clock::now() - sent, std::chrono::seconds(3));  // not the 30 s of the sleep
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(dir_entries("runs"), Ids{key_of("pack")});
  EXPECT_EQ(dir_entries("tmp"), Ids{});
  EXPECT_EQ(status_of("pack"), "fresh");
  EXPECT_EQ(status_of("consolidate"), "missing");
}

TEST_F(InterruptTest, ACtrlCThatReachesTheProgramsTooCountsAsAStopNotAFailure) {
  make_consolidate_slow();
  const pid_t runner = start_runner(/*own_group=*/true);
  ASSERT_TRUE(eventually([&] { return consolidate_running(); }));
  kill(-runner, SIGINT);  // the terminal signals the whole foreground job
  int status = 0;
  waitpid(runner, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(dir_entries("failed"), Ids{});
  EXPECT_EQ(dir_entries("tmp"), Ids{});
  EXPECT_EQ(status_of("consolidate"), "missing");
}

TEST_F(InterruptTest, AStoppedRunsCheckpointIsKeptAndTheNextRunResumesItToTheSameOutput) {
  const ExecutionSummary whole = run();  // uninterrupted, for the output to compare with
  ASSERT_EQ(whole.count(Outcome::ran), 6u) << log_;
  const std::string uninterrupted = io::data_hash(output_of("fit"));
  fs::remove_all(store_root());
  fs::remove(lock_path());

  set_config("consolidate", testing::fake_config(2, "  steps: 200\n  step_seconds: 0.01\n"));
  const pid_t runner = start_runner();
  ASSERT_TRUE(eventually([&] { return checkpoint_step() >= 20; }));
  kill(runner, SIGTERM);
  int status = 0;
  waitpid(runner, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(dir_entries("tmp"), Ids{});
  ASSERT_EQ(dir_entries("resume").size(), 1u);  // consolidate's key
  const std::string key = dir_entries("resume")[0];
  const std::string parked = store_root() + "/resume/" + key + "/out.checkpoint.h5";
  const long stopped_at = std::stol(testing::read_text(parked).substr(5));
  EXPECT_GE(stopped_at, 20);
  EXPECT_LT(stopped_at, 200);

  const ExecutionSummary rerun = run();
  EXPECT_EQ(rerun.ids(Outcome::fresh), Ids{"pack"}) << log_;
  EXPECT_TRUE(contains(log_, "consolidate (triax-fake-stage): missing; resuming its checkpoint")) << log_;
  const std::string consolidate_log = testing::read_text(store().log_path(key_of("consolidate")));
  EXPECT_TRUE(contains(consolidate_log, "resumed at step " + std::to_string(stopped_at))) << consolidate_log;
  EXPECT_EQ(key_of("consolidate"), key);
  EXPECT_EQ(dir_entries("resume"), Ids{});  // used up
  // The stopped attempt's log stays with the run that finished it.
  const std::string earlier =
      testing::read_text(store().entry_dir(key_of("consolidate")) + "/log.earlier-attempts.txt");
  EXPECT_TRUE(contains(earlier, "stopped at step " + std::to_string(stopped_at))) << earlier;
  // The artifacts do not depend on the stop (the fake's steps change nothing;
  // the stages' own resume tests show it for real protocols).
  EXPECT_EQ(io::data_hash(output_of("fit")), uninterrupted);
}

TEST(InterruptSummary, SaysWhetherAnInterruptedRunsCheckpointWasKept) {
  ExecutionSummary summary;
  summary.interrupted = true;
  summary.runs = {{"shear[p=100]", Outcome::interrupted, "k1", "exit 3", "", 9.0, true},
                  {"fit", Outcome::interrupted, "k2", "killed by signal 15", "", 1.0, false}};
  const std::string text = summary_text(summary);
  EXPECT_TRUE(contains(text, "interrupted: shear[p=100] (its checkpoint is kept: the next run resumes it)")) << text;
  EXPECT_TRUE(contains(text, "interrupted: fit (not kept)")) << text;
}

TEST_F(InterruptTest, AKilledRunnersCheckpointIsFoundInTmpAndResumed) {
  set_config("consolidate", testing::fake_config(2, "  steps: 200\n  step_seconds: 0.01\n"));
  const pid_t runner = start_runner();
  ASSERT_TRUE(eventually([&] { return checkpoint_step() >= 20; }));
  kill(runner, SIGKILL);  // the program gets SIGTERM (PR_SET_PDEATHSIG): it stops and checkpoints
  int status = 0;
  waitpid(runner, &status, 0);
  ASSERT_TRUE(eventually([&] {
    const Ids tmp = dir_entries("tmp");
    return tmp.size() == 1 && contains(testing::read_text(store_root() + "/tmp/" + tmp[0] + "/log.txt"), "stopped at");
  }));
  const ExecutionSummary rerun = run();
  EXPECT_TRUE(contains(log_, "resuming its checkpoint")) << log_;
  EXPECT_EQ(rerun.count(Outcome::ran), 5u) << log_;  // all but pack
  EXPECT_TRUE(contains(testing::read_text(store().log_path(key_of("consolidate"))), "resumed at step"));
}

TEST_F(InterruptTest, AFailedRunsCheckpointIsNotResumed) {
  // A program that ends with an error would only repeat it: its attempt
  // goes to failed/ whole, and the next starts over.
  set_config("consolidate", testing::fake_config(2, "  steps: 3\n  step_seconds: 0\n  fail: true\n"));
  EXPECT_EQ(run().count(Outcome::failed), 1u);
  EXPECT_EQ(dir_entries("resume"), Ids{});
}

TEST_F(InterruptTest, ASecondRunnerOnALockedStoreSaysWhoHasItAndDoesNotWait) {
  const StoreLock held(store_root());
  std::ostringstream log;
  try {
    run_pipeline(plan_, Workspace{store_root(), lookup()}, 1, {}, log);
    FAIL() << "no StoreBusy";
  } catch (const StoreBusy& busy) {
    EXPECT_EQ(std::string(busy.what()), "the store " + store_root() + " is in use by another triax (pid " +
                                            std::to_string(getpid()) + "); wait for it or use --store");
  }
  EXPECT_EQ(dir_entries("runs"), Ids{});
}

TEST_F(InterruptTest, TheStoreLockIsFreeAgainWhenItsHolderEnds) {
  { const StoreLock first(store_root()); }
  EXPECT_NO_THROW(StoreLock second(store_root()));
}

}  // namespace
}  // namespace triax::pipeline::testing
