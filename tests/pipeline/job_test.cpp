// `triax job` (job.hpp): one run of a plan as a SLURM job runs it, beside
// other jobs in one store, giving what a local `triax run` gives.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "io/data_hash.hpp"
#include "pipeline/commands.hpp"
#include "pipeline/job.hpp"
#include "runner_test_support.hpp"

namespace triax::pipeline::testing {
namespace {

using Clock = std::chrono::steady_clock;

class JobTest : public RunnerTest {
 protected:
  Workspace workspace() const { return Workspace{store_root(), lookup()}; }

  // One `triax job` in this process, its log in job_log_.
  int job(const std::string& id, double lock_timeout_seconds = 60.0) {
    std::ostringstream log;
    const int code = run_job(plan_, workspace(), id, log, JobSettings{lock_timeout_seconds});
    job_log_ = log.str();
    return code;
  }
  // The same in a child process; returns its pid.
  pid_t start_job(const std::string& id) {
    const pid_t pid = fork();
    if (pid == 0) {
      std::ostringstream log;
      int code = 99;
      try {
        code = run_job(plan_, workspace(), id, log);
      } catch (...) {
      }
      _exit(code);
    }
    return pid;
  }
  static int exit_code(pid_t pid) {
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  // A child that holds the store lock exclusively (as a submitter does)
  // for `seconds`; returns once it holds it.
  pid_t start_submitter(double seconds) {
    int ready[2];
    EXPECT_EQ(pipe(ready), 0);
    const pid_t pid = fork();
    if (pid == 0) {
      close(ready[0]);
      try {
        const StoreLock held(store_root());
        (void)!write(ready[1], "x", 1);
        std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
      } catch (...) {
      }
      _exit(0);
    }
    close(ready[1]);
    char byte = 0;
    EXPECT_EQ(read(ready[0], &byte, 1), 1);
    close(ready[0]);
    return pid;
  }

  std::string job_log_;
};

TEST_F(JobTest, AJobGivesTheKeyOutputAndLockEntryOfALocalRunAndIsThenANoOp) {
  // consolidate (and pack) published by a local run, as earlier jobs would.
  ASSERT_EQ(run(1, {"consolidate"}).count(Outcome::ran), 2u) << log_;
  ASSERT_EQ(job("shear[p=100]"), 0) << job_log_;
  EXPECT_TRUE(contains(job_log_, "run shear[p=100] (triax-fake-stage, key ")) << job_log_;
  EXPECT_TRUE(contains(job_log_, "shear[p=100] ok ")) << job_log_;
  const LockEntry by_job = lock().runs.at("shear[p=100]");
  const std::string output_by_job = io::data_hash(output_of("shear[p=100]"));
  EXPECT_EQ(by_job.output, output_by_job);
  EXPECT_EQ(lock().runs.size(), 3u);  // pack and consolidate kept
  EXPECT_TRUE(fs::exists(store().named_path("chain", "shear[p=100]") + "/out.h5"));
  EXPECT_EQ(dir_entries("tmp"), Ids{});
  // The run's readers see it fresh, and a second job does nothing.
  EXPECT_EQ(status_of("shear[p=100]"), "fresh");
  ASSERT_EQ(job("shear[p=100]"), 0) << job_log_;
  EXPECT_TRUE(contains(job_log_, "fresh (key " + by_job.key + "): nothing to run")) << job_log_;
  EXPECT_EQ(lock().runs.at("shear[p=100]"), by_job);

  // A local `triax run` from scratch: the same key, output and entry.
  fs::remove_all(store_root());
  fs::remove(lock_path());
  ASSERT_EQ(run(1, {"shear[p=100]"}).count(Outcome::ran), 3u) << log_;
  EXPECT_EQ(lock().runs.at("shear[p=100]"), by_job);
  EXPECT_EQ(io::data_hash(output_of("shear[p=100]")), output_by_job);
}

TEST_F(JobTest, ALocalRunFindsWhatJobsRanFresh) {
  for (const std::string& id : all_ids()) ASSERT_EQ(job(id), 0) << id << ": " << job_log_;
  const ExecutionSummary rerun = run();
  EXPECT_EQ(rerun.count(Outcome::fresh), plan_.runs.size()) << log_;
}

TEST_F(JobTest, AnInputNotInTheStoreIsNamedAndNothingRuns) {
  EXPECT_EQ(job("consolidate"), 1);
  EXPECT_TRUE(contains(job_log_, "input pack is not in the store (missing)")) << job_log_;
  EXPECT_EQ(dir_entries("runs"), Ids{});
  EXPECT_FALSE(fs::exists(lock_path()));
}

TEST_F(JobTest, AnUnknownRunIsBadInput) {
  EXPECT_EQ(job("nowhere"), 2);
  EXPECT_TRUE(contains(job_log_, "no run nowhere in ")) << job_log_;
}

TEST_F(JobTest, AFailingProgramExits1WithItsLogInFailed) {
  set_config("other", fake_config(6, "  fail: true\n"));
  EXPECT_EQ(job("other"), 1);
  EXPECT_TRUE(contains(job_log_, "other FAILED (exit 2)")) << job_log_;
  const std::vector<std::string> failed = dir_entries("failed");
  ASSERT_EQ(failed.size(), 1u);
  const std::string log = store_root() + "/failed/" + failed[0] + "/log.txt";
  EXPECT_TRUE(contains(job_log_, "log: " + log)) << job_log_;
  EXPECT_TRUE(contains(read_text(log), "failing on purpose"));
  EXPECT_EQ(dir_entries("runs"), Ids{});
  EXPECT_EQ(dir_entries("tmp"), Ids{});
  EXPECT_FALSE(fs::exists(lock_path()));
}

TEST_F(JobTest, ALeftoverOfAKilledAttemptAtTheKeyIsRemovedAndRedone) {
  ASSERT_EQ(job("other"), 0) << job_log_;
  const std::string key = key_of("other");
  fs::remove_all(store().entry_dir(key));
  fs::create_directories(store_root() + "/tmp/" + key + ".999999");
  std::ofstream(store_root() + "/tmp/" + key + ".999999/out.h5") << "half";
  fs::create_directories(store_root() + "/tmp/unrelated.1");
  ASSERT_EQ(job("other"), 0) << job_log_;
  EXPECT_TRUE(contains(job_log_, "left by an earlier attempt")) << job_log_;
  EXPECT_EQ(dir_entries("tmp"), Ids{"unrelated.1"});  // another job's: not touched
  EXPECT_EQ(status_of("other"), "fresh");
}

TEST_F(JobTest, EightJobsAtOnceAllEndInTheLockFile) {
  Ids ids;
  for (int k = 0; k < 8; ++k) {
    ids.push_back("independent[k=" + std::to_string(k) + "]");
    add(ids.back(), "independent", 10 + k, {});
  }
  std::vector<pid_t> jobs;
  for (const std::string& id : ids) jobs.push_back(start_job(id));
  for (const pid_t pid : jobs) EXPECT_EQ(exit_code(pid), 0);
  const LockFile recorded = lock();
  for (const std::string& id : ids) EXPECT_EQ(recorded.runs.count(id), 1u) << id;
  EXPECT_EQ(recorded.runs.size(), 8u);
  EXPECT_EQ(dir_entries("tmp"), Ids{});
  for (const std::string& id : ids) EXPECT_EQ(status_of(id), "fresh") << id;
}

TEST_F(JobTest, ConcurrentLockEntriesAreNeverLost) {
  std::vector<pid_t> writers;
  for (int w = 0; w < 8; ++w) {
    const pid_t pid = fork();
    if (pid == 0) {
      int code = 0;
      try {
        for (int k = 0; k < 20; ++k)
          record_lock_entry(lock_path(), "w" + std::to_string(w) + "." + std::to_string(k),
                            LockEntry{"k", "p", "ph", "ch", {}, "o"});
      } catch (...) {
        code = 1;
      }
      _exit(code);
    }
    writers.push_back(pid);
  }
  for (const pid_t pid : writers) EXPECT_EQ(exit_code(pid), 0);
  EXPECT_EQ(lock().runs.size(), 160u);
}

TEST_F(JobTest, TwoJobsOfOneKeyRunItOnce) {
  add("twin", "twin", 6, {});  // other's program and config: other's key
  set_config("other", fake_config(6, "  sleep_seconds: 0.5\n"));
  set_config("twin", fake_config(6, "  sleep_seconds: 0.5\n"));
  const pid_t first = start_job("other");
  const pid_t second = start_job("twin");
  EXPECT_EQ(exit_code(first), 0);
  EXPECT_EQ(exit_code(second), 0);
  EXPECT_EQ(key_of("other"), key_of("twin"));
  EXPECT_EQ(dir_entries("runs"), Ids{key_of("other")});
  EXPECT_EQ(dir_entries("tmp"), Ids{});
}

TEST_F(JobTest, AJobWaitsForASubmittersExclusiveLock) {
  const pid_t submitter = start_submitter(1.0);
  const auto started = Clock::now();
  EXPECT_EQ(job("other", 30.0), 0) << job_log_;
  EXPECT_GE(std::chrono::duration<double>(Clock::now() - started).count(), 0.5);
  EXPECT_EQ(exit_code(submitter), 0);
  EXPECT_EQ(status_of("other"), "fresh");
}

TEST_F(JobTest, AJobGivesUpOnTheStoreLockAfterTheTimeout) {
  const pid_t submitter = start_submitter(30.0);
  EXPECT_EQ(job("other", 0.3), 1);
  EXPECT_TRUE(contains(job_log_, "the store " + store().root() + " has been in use by another triax (pid " +
                                     std::to_string(submitter) + ") for more than 0.3 s; gave up"))
      << job_log_;
  kill(submitter, SIGKILL);
  exit_code(submitter);
  EXPECT_EQ(dir_entries("runs"), Ids{});
}

TEST_F(JobTest, AJobHoldsTheStoreSharedSoARunnerFindsItBusy) {
  const StoreLock job_lock(store_root(), SharedWait{1.0});
  const StoreLock other_job(store_root(), SharedWait{1.0});  // jobs run side by side
  try {
    const StoreLock runner(store_root());
    ADD_FAILURE() << "an exclusive lock beside jobs";
  } catch (const StoreBusy& busy) {
    EXPECT_TRUE(contains(busy.what(), "is in use by running triax jobs")) << busy.what();
  }
}

TEST_F(JobTest, SigtermStopsTheProgramAndLeavesNothing) {
  set_config("other", fake_config(6, "  sleep_seconds: 30\n"));
  const pid_t pid = start_job("other");
  ASSERT_TRUE(eventually([&] {
    for (const std::string& name : dir_entries("tmp"))
      if (contains(read_text(store_root() + "/tmp/" + name + "/log.txt"), "triax-fake-stage: value 6")) return true;
    return false;
  }));
  const auto stopped = Clock::now();
  kill(pid, SIGTERM);
  EXPECT_EQ(exit_code(pid), 143);
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - stopped).count(), 10.0);
  EXPECT_EQ(dir_entries("runs"), Ids{});
  EXPECT_EQ(dir_entries("tmp"), Ids{});
  EXPECT_EQ(dir_entries("failed"), Ids{});
  EXPECT_FALSE(fs::exists(lock_path()));
}

// A job stopped by SLURM's time limit (SIGTERM) keeps its program's
// checkpoint, so that a resubmitted job continues: runs longer than a
// partition's limit go through in pieces.
TEST_F(JobTest, ASigtermedJobKeepsItsCheckpointAndTheNextJobResumesIt) {
  set_config("other", fake_config(6, "  steps: 300\n  step_seconds: 0.01\n"));
  const pid_t pid = start_job("other");
  ASSERT_TRUE(eventually([&] {
    for (const std::string& name : dir_entries("tmp"))
      if (read_text(store_root() + "/tmp/" + name + "/out.checkpoint.h5").rfind("step 2", 0) == 0) return true;
    return false;
  }));
  kill(pid, SIGTERM);
  EXPECT_EQ(exit_code(pid), 143);
  EXPECT_EQ(dir_entries("runs"), Ids{});
  ASSERT_EQ(dir_entries("resume").size(), 1u);
  EXPECT_EQ(exit_code(start_job("other")), 0);
  ASSERT_EQ(dir_entries("runs").size(), 1u);
  EXPECT_TRUE(contains(read_text(store_root() + "/runs/" + dir_entries("runs")[0] + "/log.txt"), "resumed at step"));
  EXPECT_EQ(dir_entries("resume"), Ids{});
}

#ifdef TRIAX_RUNNER
// The subcommand the SLURM jobs run, on a pipeline file.
TEST_F(JobTest, TheTriaxJobCommandRunsOneRunAndReportsByItsExitStatus) {
  std::ofstream(file("pipe.yaml")) << "stages:\n"
                                      "  a:\n"
                                      "    program: triax-fake-stage\n"
                                      "    config: {fake: {value: 1}}\n"
                                      "  b:\n"
                                      "    program: triax-fake-stage\n"
                                      "    foreach: {v: [2, 3]}\n"
                                      "    inputs: [a]\n"
                                      "    set: {fake.value: \"${v}\"}\n";
  const auto triax = [&](const std::string& args) {
    const std::string command = "cd '" + dir_.string() + "' && env -u TRIAX_STORE -u SLURM_CPUS_PER_TASK '" +
                                TRIAX_RUNNER + "' " + args + " --store cli-store > out.txt 2> err.txt";
    const int status = std::system(command.c_str());
    job_log_ = read_text(file("err.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(triax("job pipe.yaml 'b[v=2]'"), 1);
  EXPECT_TRUE(contains(job_log_, "input a is not in the store")) << job_log_;
  EXPECT_EQ(triax("job pipe.yaml a"), 0) << job_log_;
  EXPECT_EQ(triax("job pipe.yaml 'b[v=2]'"), 0) << job_log_;
  EXPECT_TRUE(contains(job_log_, "b[v=2] ok")) << job_log_;
  EXPECT_EQ(triax("job pipe.yaml 'b[v=2]'"), 0) << job_log_;
  EXPECT_TRUE(contains(job_log_, "nothing to run")) << job_log_;
  EXPECT_EQ(triax("job pipe.yaml 'b[v=9]'"), 2) << job_log_;
  // A local run takes what the jobs made as fresh.
  EXPECT_EQ(triax("run pipe.yaml"), 0) << job_log_;
  EXPECT_TRUE(contains(job_log_, "1 ran, 2 fresh")) << job_log_;
}
#endif

}  // namespace
}  // namespace triax::pipeline::testing
