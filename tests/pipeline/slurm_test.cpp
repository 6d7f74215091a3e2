// `triax run --executor slurm` and `triax status` with jobs (issue 7):
// first against a fake SLURM (the commands' answers scripted, jobs run
// in-process by run_job when the fake "schedules" them), then against a
// real one-node cluster (tests/slurm/one_node_cluster.sh), which the
// SlurmCluster tests skip, loudly, when it cannot be started.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <thread>

#include "pipeline/commands.hpp"
#include "pipeline/job.hpp"
#include "pipeline/slurm_client.hpp"
#include "pipeline/slurm_submit.hpp"
#include "runner_test_support.hpp"

#ifndef TRIAX_RUNNER
#error "TRIAX_RUNNER (the path of triax) must be defined by tests/CMakeLists.txt"
#endif
#ifndef TRIAX_ONE_NODE_CLUSTER
#error "TRIAX_ONE_NODE_CLUSTER (tests/slurm/one_node_cluster.sh) must be defined by tests/CMakeLists.txt"
#endif

namespace triax::pipeline::testing {
namespace {

// SLURM as far as triax sees it. sbatch queues a job (PENDING) and
// answers its id; `schedule` (called at each squeue, or by the test)
// runs the queued jobs in submission order by `execute`, or cancels one
// whose afterok dependency did not complete. States can also be set by
// the test. `scontrol show job` knows ended jobs; `forget` drops a job.
class FakeSlurm : public CommandRunner {
 public:
  struct Job {
    std::vector<std::string> argv;
    std::string script;
    std::string state = "PENDING";
    std::string reason;
    std::string exit_code = "0:0";
    std::vector<std::string> after;
    bool forgotten = false;
  };

  CommandResult run(const std::vector<std::string>& argv, const std::string& input) override {
    calls.push_back(argv);
    const std::string& command = argv.front();
    if (command == "sbatch") {
      if (fail_sbatch_after >= 0 && static_cast<int>(order.size()) >= fail_sbatch_after)
        return {1, "", "sbatch: error: Batch job submission failed: Invalid account"};
      const std::string id = std::to_string(next_id++);
      Job job{argv, input, "PENDING", "", "0:0", {}, false};
      for (const std::string& word : argv)
        if (word.rfind("--dependency=afterok:", 0) == 0) {
          std::string rest = word.substr(std::string("--dependency=afterok:").size());
          for (std::size_t start = 0;;) {
            const auto colon = rest.find(':', start);
            job.after.push_back(rest.substr(start, colon - start));
            if (colon == std::string::npos) break;
            start = colon + 1;
          }
        }
      jobs[id] = job;
      order.push_back(id);
      return {0, id + "\n", ""};
    }
    if (command == "squeue") {
      if (auto_schedule) schedule();
      std::string out;
      for (const std::string& id : order) {
        const Job& job = jobs[id];
        if (job.forgotten || (!is_live(job.state) && squeue_forgets_ended)) continue;
        out += id + "|" + job.state + "|" + (job.reason.empty() ? "None" : job.reason) + "\n";
      }
      return {0, out, ""};
    }
    if (command == "scontrol") {
      const auto found = jobs.find(argv.back());
      if (found == jobs.end() || found->second.forgotten)
        return {1, "", "slurm_load_jobs error: Invalid job id specified"};
      const Job& job = found->second;
      return {0,
              "JobId=" + argv.back() + " JobName=x UserId=root(0) JobState=" + job.state +
                  " Reason=" + (job.reason.empty() ? "None" : job.reason) + " Dependency=(null) ExitCode=" +
                  job.exit_code + "\n",
              ""};
    }
    if (command == "scancel") {
      for (std::size_t k = 1; k < argv.size(); ++k) {
        jobs[argv[k]].state = "CANCELLED";
        cancelled.push_back(argv[k]);
      }
      return {0, "", ""};
    }
    return {127, "", "no such command"};
  }

  // Runs or cancels every pending job whose dependencies ended.
  void schedule() {
    for (const std::string& id : order) {
      Job& job = jobs[id];
      if (job.state != "PENDING") continue;
      bool ready = true, never = false;
      for (const std::string& after : job.after) {
        const std::string& state = jobs[after].state;
        if (state == "PENDING" || state == "RUNNING") ready = false;
        if (!is_live(state) && state != "COMPLETED") never = true;
      }
      if (never) {
        job.state = "CANCELLED";
        job.reason = "DependencyNeverSatisfied";
        continue;
      }
      if (!ready || !execute) continue;
      const int code = execute(run_id_of(job));
      job.state = code == 0 ? "COMPLETED" : "FAILED";
      job.exit_code = std::to_string(code) + ":0";
    }
  }

  static std::string run_id_of(const Job& job) {
    for (const std::string& word : job.argv)
      if (word.rfind("--job-name=triax:", 0) == 0) {
        const std::string name = word.substr(std::string("--job-name=triax:").size());
        return name.substr(name.find(':') + 1);
      }
    return "";
  }

  std::vector<std::string> sbatch_argv(const std::string& run_id) const {
    for (const auto& [id, job] : jobs)
      if (run_id_of(job) == run_id) return job.argv;
    return {};
  }
  std::vector<std::string> submitted_runs() const {
    std::vector<std::string> runs;
    for (const std::string& id : order) runs.push_back(run_id_of(jobs.at(id)));
    return runs;
  }

  std::map<std::string, Job> jobs;
  std::vector<std::string> order;  // job ids as submitted
  std::vector<std::vector<std::string>> calls;
  std::vector<std::string> cancelled;
  std::function<int(const std::string& run_id)> execute;
  bool auto_schedule = false;
  bool squeue_forgets_ended = false;
  int fail_sbatch_after = -1;
  int next_id = 100;
};

class SlurmSubmitTest : public RunnerTest {
 protected:
  void SetUp() override {
    RunnerTest::SetUp();
    settings_.triax_program = "/opt/triax/bin/triax";
    settings_.poll_seconds = 0.0;
  }
  Workspace workspace() const { return {store_root(), lookup()}; }
  int submit(const Ids& targets = {}) {
    SlurmClient client(fake_);
    std::ostringstream log;
    const int code = submit_pipeline(plan_, workspace(), targets, settings_, client, log);
    out_ = log.str();
    return code;
  }
  std::string status() {
    SlurmClient client(fake_);
    std::ostringstream out;
    show_status(plan_, workspace(), out, &client);
    return out.str();
  }
  // The fake's jobs run as SLURM would run them: `triax job`, in-process.
  void run_jobs_for_real() {
    fake_.auto_schedule = true;
    fake_.execute = [this](const std::string& run_id) {
      std::ostringstream log;
      const int code = run_job(plan_, workspace(), run_id, log);
      job_logs_ += log.str();
      return code;
    };
  }
  std::string slurm_dir() const { return store_root() + "/slurm/chain"; }
  std::string job_of(const std::string& run_id) const {
    for (const std::string& id : fake_.order)
      if (FakeSlurm::run_id_of(fake_.jobs.at(id)) == run_id) return id;
    return "";
  }

  FakeSlurm fake_;
  SlurmSettings settings_;
  std::string out_;
  std::string job_logs_;
};

TEST_F(SlurmSubmitTest, EveryRunIsOneSbatchJobDependingOnItsInputsJobs) {
  planned("fit").resources = Resources{4, "4G", "02:00:00"};
  settings_.partition = "short";
  settings_.account = "geo";
  settings_.options = {"qos=low", "constraint=skylake"};
  ASSERT_EQ(submit(), 0) << out_;
  EXPECT_EQ(fake_.submitted_runs(), all_ids());
  const std::string store = store_root();
  EXPECT_EQ(fake_.sbatch_argv("pack"),
            (Ids{"sbatch", "--parsable", "--job-name=triax:chain:pack", "--output=" + slurm_dir() + "/pack.%j.log",
                 "--chdir=" + dir_.string(), "--kill-on-invalid-dep=yes", "--partition=short", "--account=geo",
                 "--qos=low", "--constraint=skylake"}));
  EXPECT_EQ(fake_.sbatch_argv("consolidate")[5], "--dependency=afterok:100");
  EXPECT_EQ(fake_.sbatch_argv("fit"),
            (Ids{"sbatch", "--parsable", "--job-name=triax:chain:fit", "--output=" + slurm_dir() + "/fit.%j.log",
                 "--chdir=" + dir_.string(), "--dependency=afterok:102:103", "--kill-on-invalid-dep=yes",
                 "--cpus-per-task=4", "--mem=4G", "--time=02:00:00", "--partition=short", "--account=geo",
                 "--qos=low", "--constraint=skylake"}));
  EXPECT_EQ(fake_.jobs.at("104").script,
            "#!/bin/sh\n# triax: run fit of chain (triax run --executor slurm)\n"
            "exec '/opt/triax/bin/triax' job '" + plan_.file + "' 'fit' --store '" + store + "'\n");
  EXPECT_TRUE(contains(out_, "submitted pack as job 100 (missing), log: " + slurm_dir() + "/pack.100.log\n")) << out_;
  EXPECT_TRUE(contains(out_, "submitted fit as job 104 (waits for shear[p=100], shear[p=200])")) << out_;
  EXPECT_TRUE(contains(out_, "follow them with: triax status " + plan_.file)) << out_;

  const JobsFile jobs = read_jobs_file(slurm_dir() + "/jobs.yaml");
  ASSERT_EQ(jobs.jobs.size(), 6u);
  EXPECT_EQ(jobs.jobs[4].run_id, "fit");
  EXPECT_EQ(jobs.jobs[4].job_id, "104");
  EXPECT_EQ(jobs.jobs[4].log, slurm_dir() + "/fit.104.log");
  EXPECT_EQ(jobs.jobs[4].inputs, (Ids{"shear[p=100]", "shear[p=200]"}));
  EXPECT_EQ(jobs.jobs[0].inputs, Ids{});
  EXPECT_FALSE(jobs.submitted.empty());
  const std::string text = read_text(slurm_dir() + "/jobs.yaml");
  EXPECT_TRUE(contains(text, "  - run: fit\n    job: \"104\"\n    submitted: ")) << text;
  EXPECT_TRUE(contains(text, "    inputs: [shear[p=100], shear[p=200]]\n") ||
              contains(text, "    inputs: [\"shear[p=100]\", \"shear[p=200]\"]\n"))
      << text;
  EXPECT_EQ(read_jobs_file(slurm_dir() + "/jobs.yaml"), jobs);
}

TEST_F(SlurmSubmitTest, AnEarlierSubmissionsLiveJobsRefuseANewOne) {
  ASSERT_EQ(submit(), 0) << out_;
  fake_.jobs["100"].state = "COMPLETED";
  fake_.jobs["101"].state = "RUNNING";
  EXPECT_EQ(submit(), 1);
  EXPECT_TRUE(contains(out_, "not submitting: 5 job(s) of an earlier submission of chain are still pending or running: "
                             "consolidate (job 101 RUNNING), shear[p=100] (job 102 PENDING)"))
      << out_;
  EXPECT_EQ(fake_.order.size(), 6u);
  // Once they ended (here: failed, so nothing is fresh) a new submission goes in.
  for (auto& [id, job] : fake_.jobs) job.state = "FAILED";
  EXPECT_EQ(submit(), 0) << out_;
  EXPECT_EQ(fake_.order.size(), 12u);
}

TEST_F(SlurmSubmitTest, FreshRunsAreNotSubmittedAndReadersOfFreshInputsHaveNoDependency) {
  run();
  set_config("shear[p=200]", fake_config(4, "  comment: changed\n"));
  ASSERT_EQ(submit(), 0) << out_;
  EXPECT_EQ(fake_.submitted_runs(), (Ids{"shear[p=200]", "fit"}));
  EXPECT_EQ(fake_.sbatch_argv("shear[p=200]")[5], "--kill-on-invalid-dep=yes");
  EXPECT_EQ(fake_.sbatch_argv("fit")[5], "--dependency=afterok:100");
  EXPECT_TRUE(contains(out_, "pack fresh\nconsolidate fresh\nshear[p=100] fresh\n")) << out_;
  EXPECT_TRUE(contains(out_, "submitted 2 job(s), 4 run(s) fresh")) << out_;
}

TEST_F(SlurmSubmitTest, AFailedSbatchCancelsWhatWasSubmittedAndWritesNoJobsFile) {
  fake_.fail_sbatch_after = 2;
  EXPECT_EQ(submit(), 1);
  EXPECT_TRUE(contains(out_, "sbatch failed (exit 1): sbatch: error: Batch job submission failed: Invalid account"))
      << out_;
  EXPECT_EQ(fake_.cancelled, (Ids{"100", "101"}));
  EXPECT_FALSE(fs::exists(slurm_dir() + "/jobs.yaml"));
}

TEST_F(SlurmSubmitTest, StatusShowsEachJobsIdStateAndLog) {
  ASSERT_EQ(submit(), 0) << out_;
  fake_.jobs["100"].state = "COMPLETED";
  fake_.jobs["101"].state = "FAILED";
  fake_.jobs["101"].exit_code = "1:0";
  fake_.jobs["102"].state = "CANCELLED";
  fake_.jobs["102"].reason = "DependencyNeverSatisfied";
  fake_.jobs["103"].state = "TIMEOUT";
  fake_.jobs["104"].state = "PENDING";
  fake_.jobs["104"].reason = "DependencyNeverSatisfied";
  fake_.jobs["105"].state = "RUNNING";
  const std::string text = status();
  const std::string logs = slurm_dir();
  EXPECT_TRUE(contains(text, "pack          missing; job 100 COMPLETED, log: " + logs + "/pack.100.log\n")) << text;
  EXPECT_TRUE(contains(text, "consolidate   waits for pack; job 101 FAILED exit 1:0, log: " + logs +
                                 "/consolidate.101.log\n"))
      << text;
  EXPECT_TRUE(contains(text, "shear[p=100]  cancelled: input consolidate failed; job 102 CANCELLED(dependency), log: " +
                                 logs + "/shear[p=100].102.log\n"))
      << text;
  EXPECT_TRUE(contains(text, "shear[p=200]  cancelled: input consolidate failed; job 103 CANCELLED(dependency)"))
      << text;
  EXPECT_TRUE(contains(text, "fit           waits for shear[p=100], shear[p=200]; job 104 PENDING "
                             "(DependencyNeverSatisfied), log: "))
      << text;
  EXPECT_TRUE(contains(text, "other         missing; job 105 RUNNING, log: " + logs + "/other.105.log\n")) << text;
  // A store without submissions shows no jobs.
  fs::remove(slurm_dir() + "/jobs.yaml");
  EXPECT_FALSE(contains(status(), "job ")) << status();
}

TEST_F(SlurmSubmitTest, WaitRunsTheJobsThenSummarisesLikeALocalRun) {
  set_config("shear[p=100]", fake_config(3, "  fail: true\n"));
  run_jobs_for_real();
  settings_.wait = true;
  EXPECT_EQ(submit(), 1) << out_;
  EXPECT_TRUE(contains(out_, "job 100 pack: COMPLETED\n")) << out_;
  EXPECT_TRUE(contains(out_, "job 102 shear[p=100]: FAILED exit 1:0\n")) << out_;
  EXPECT_TRUE(contains(out_, "job 104 fit: CANCELLED(dependency) (cancelled: input shear[p=100] failed)\n")) << out_;
  EXPECT_TRUE(contains(out_, "4 ran, 0 fresh, 1 failed, 1 blocked\n"
                             "  failed: shear[p=100] (job 102 FAILED exit 1:0), log: " +
                                 slurm_dir() + "/shear[p=100].102.log\n"
                             "  blocked: fit (cancelled: input shear[p=100] failed, job 104)"))
      << out_ << job_logs_;
  EXPECT_EQ(status_of("other"), "fresh");
  EXPECT_EQ(status_of("shear[p=200]"), "fresh");
  const std::string text = status();
  EXPECT_TRUE(contains(text, "fit           cancelled: input shear[p=100] failed; job 104 CANCELLED(dependency)"))
      << text;
  EXPECT_TRUE(contains(text, "other         fresh; job 105 COMPLETED, log: ")) << text;

  // The rerun (fixed) submits only the failed run and its reader.
  set_config("shear[p=100]", fake_config(3));
  EXPECT_EQ(submit(), 0) << out_ << job_logs_;
  EXPECT_EQ(fake_.submitted_runs().size(), 8u);
  EXPECT_EQ(fake_.submitted_runs()[6], "shear[p=100]");
  EXPECT_EQ(fake_.submitted_runs()[7], "fit");
  EXPECT_TRUE(contains(out_, "2 ran, 4 fresh, 0 failed, 0 blocked")) << out_;
  for (const RunStatus& s : statuses()) EXPECT_EQ(s.state, RunState::fresh) << s.id;
}

TEST_F(SlurmSubmitTest, JobsSlurmForgotAreJudgedByTheStore) {
  run_jobs_for_real();
  fake_.squeue_forgets_ended = true;
  settings_.wait = true;
  ASSERT_EQ(submit(), 0) << out_ << job_logs_;
  for (auto& [id, job] : fake_.jobs) job.forgotten = true;
  const std::string text = status();
  EXPECT_TRUE(contains(text, "fit           fresh; job 104 COMPLETED, log: ")) << text;
  // And a forgotten job whose run is not in the store is UNKNOWN, ended.
  set_config("other", fake_config(60));
  EXPECT_TRUE(contains(status(), "other         stale: config changed (fake.value: 6 -> 60); job 105 UNKNOWN, log: "))
      << status();
  fake_.execute = nullptr;
  settings_.wait = false;
  EXPECT_EQ(submit(), 0) << out_;  // nothing live: not refused
  EXPECT_EQ(fake_.submitted_runs().back(), "other");
}

// The triax executable with sbatch, squeue and scontrol replaced on PATH
// by scripts that record their arguments (and sbatch its stdin).
TEST(SlurmCliTest, RunWithTheSlurmExecutorCallsSbatchWithTheJobScriptOnItsStdin) {
  const fs::path dir = fs::path(::testing::TempDir()) / "SlurmCliTest";
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  const auto script = [&](const std::string& name, const std::string& body) {
    std::ofstream(dir / "bin" / name) << "#!/bin/sh\n" << body;
    fs::permissions(dir / "bin" / name, fs::perms::owner_all);
  };
  script("sbatch", "echo \"$@\" >> \"" + (dir / "sbatch.args").string() + "\"\ncat >> \"" +
                       (dir / "sbatch.stdin").string() + "\"\nn=$(cat \"" + (dir / "n").string() +
                       "\" 2>/dev/null || echo 40)\nn=$((n + 1))\necho $n > \"" + (dir / "n").string() +
                       "\"\necho \"$n;cluster\"\n");
  script("squeue", "exit 0\n");
  script("scontrol", "echo 'slurm_load_jobs error: Invalid job id specified' >&2\nexit 1\n");
  std::ofstream(dir / "pipe.yaml") << "stages:\n  a: {program: triax-fake-stage}\n"
                                      "  b: {program: triax-fake-stage, inputs: [a], resources: {cpus: 2}}\n";
  const std::string command = "cd '" + dir.string() + "' && PATH='" + (dir / "bin").string() + ":'\"$PATH\" '" +
                              TRIAX_RUNNER + "' run pipe.yaml --store s --executor slurm --slurm-opt qos=low "
                              "--slurm-opt exclusive=user b -j 3 > out.txt 2> err.txt";
  const int status = std::system(command.c_str());
  const std::string err = read_text((dir / "err.txt").string());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << err;
  EXPECT_TRUE(contains(err, "-j is ignored with --executor slurm")) << err;
  EXPECT_TRUE(contains(err, "submitted a as job 41 (missing)")) << err;
  EXPECT_TRUE(contains(err, "submitted b as job 42 (waits for a)")) << err;
  const std::string store = (dir / "s").string();
  EXPECT_EQ(read_text((dir / "sbatch.args").string()),
            "--parsable --job-name=triax:pipe:a --output=" + store + "/slurm/pipe/a.%j.log --chdir=" + dir.string() +
                " --kill-on-invalid-dep=yes --qos=low --exclusive=user\n"
                "--parsable --job-name=triax:pipe:b --output=" + store + "/slurm/pipe/b.%j.log --chdir=" +
                dir.string() + " --dependency=afterok:41 --kill-on-invalid-dep=yes --cpus-per-task=2 --qos=low "
                "--exclusive=user\n");
  EXPECT_TRUE(contains(read_text((dir / "sbatch.stdin").string()),
                       "exec '" + fs::canonical(TRIAX_RUNNER).string() + "' job '" + (dir / "pipe.yaml").string() +
                           "' 'b' --store '" + store + "'\n"));
  EXPECT_EQ(read_jobs_file(store + "/slurm/pipe/jobs.yaml").jobs.size(), 2u);
  // Status: jobs SLURM does not know, runs not in the store: UNKNOWN.
  std::system(("cd '" + dir.string() + "' && PATH='" + (dir / "bin").string() + ":'\"$PATH\" '" + TRIAX_RUNNER +
               "' status pipe.yaml --store s > out.txt 2> err.txt")
                  .c_str());
  const std::string out = read_text((dir / "out.txt").string());
  EXPECT_TRUE(contains(out, "b  waits for a; job 42 UNKNOWN, log: " + store + "/slurm/pipe/b.42.log\n")) << out;
}

// ---------------------------------------------------------------------------
// A real one-node SLURM cluster.

std::string shell_output(const std::string& command, int* exit_code) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) {
    *exit_code = -1;
    return out;
  }
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = ::pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
}

class SlurmClusterTest : public io::testing::FreshDirTest {
 protected:
  static void SetUpTestSuite() {
    skip_reason_.clear();
    // ctest runs each test in its own process, in parallel: one cluster at
    // a time (two starting at once race for the same ports).
    lock_fd_ = ::open("/tmp/triax-one-node-cluster.lock", O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ >= 0) ::flock(lock_fd_, LOCK_EX);
    char pattern[] = "/tmp/triax-slurm-cluster-XXXXXX";
    if (::mkdtemp(pattern) == nullptr) {
      skip_reason_ = "cannot make a temporary directory for the cluster";
      return;
    }
    cluster_dir_ = pattern;
    int code = 0;
    const std::string out = shell_output("'" + std::string(TRIAX_ONE_NODE_CLUSTER) + "' start '" + cluster_dir_ +
                                             "' 2> '" + cluster_dir_ + "/start.err'",
                                         &code);
    const std::string err = read_text(cluster_dir_ + "/start.err");
    if (code != 0) {
      skip_reason_ = (code == 77 ? "one_node_cluster.sh start exited 77 (no SLURM here): "
                                 : "one_node_cluster.sh start failed (exit " + std::to_string(code) + "): ") +
                     err;
      std::error_code error;
      fs::remove_all(cluster_dir_, error);  // start stopped what it started
      cluster_dir_.clear();
      return;
    }
    const std::string prefix = "export SLURM_CONF=";
    const auto at = out.find(prefix);
    if (at == std::string::npos) {
      skip_reason_ = "one_node_cluster.sh start printed no SLURM_CONF: " + out;
      return;
    }
    std::string conf = out.substr(at + prefix.size());
    conf = conf.substr(0, conf.find('\n'));
    if (conf.size() >= 2 && conf.front() == '\'') conf = conf.substr(1, conf.size() - 2);
    ::setenv("SLURM_CONF", conf.c_str(), 1);
  }
  static void TearDownTestSuite() {
    if (!cluster_dir_.empty()) {
      int code = 0;
      shell_output("'" + std::string(TRIAX_ONE_NODE_CLUSTER) + "' stop '" + cluster_dir_ + "' 2>&1", &code);
      std::error_code error;
      fs::remove_all(cluster_dir_, error);
      cluster_dir_.clear();
      ::unsetenv("SLURM_CONF");
    }
    if (lock_fd_ >= 0) ::close(lock_fd_);
    lock_fd_ = -1;
  }
  void SetUp() override {
    if (!skip_reason_.empty()) {
      std::fprintf(stderr,
                   "\n**********************************************************************\n"
                   "*** SKIPPING %s: NO SLURM CLUSTER\n*** %s\n"
                   "**********************************************************************\n",
                   ::testing::UnitTest::GetInstance()->current_test_info()->name(), skip_reason_.c_str());
      GTEST_SKIP() << "no one-node SLURM cluster: " << skip_reason_;
    }
    FreshDirTest::SetUp();
  }

  void write(const std::string& name, const std::string& text) const {
    fs::create_directories(fs::path(file(name)).parent_path());
    std::ofstream(file(name)) << text;
  }
  // `triax ARGS` in the test's directory: its exit status; stdout and
  // stderr in out_ and err_.
  int triax(const std::string& args) {
    const std::string command = "cd '" + dir_.string() + "' && env -u TRIAX_STORE '" + TRIAX_RUNNER + "' " + args +
                                " > out.txt 2> err.txt";
    const int status = std::system(command.c_str());
    out_ = read_text(file("out.txt"));
    err_ = read_text(file("err.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  JobsFile jobs(const std::string& store, const std::string& plan) const {
    return read_jobs_file(file(store) + "/slurm/" + plan + "/jobs.yaml");
  }
  std::string squeue_state(const std::string& job) {
    int code = 0;
    std::string out = shell_output("squeue --noheader --states=all --format=%T --jobs=" + job + " 2>/dev/null", &code);
    while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
    return out;
  }

  static std::string cluster_dir_;
  static std::string skip_reason_;
  static int lock_fd_;
  std::string out_, err_;
};
int SlurmClusterTest::lock_fd_ = -1;
std::string SlurmClusterTest::cluster_dir_;
std::string SlurmClusterTest::skip_reason_;

// a -> b[v=2], b[v=3] -> c, and d on its own.
const char* const kClusterPipeline = R"(stages:
  a:
    program: triax-fake-stage
    config: {fake: {value: 1}}
    resources: {cpus: 1, memory: 100M, time: "10:00"}
  b:
    program: triax-fake-stage
    foreach: {v: [2, 3]}
    inputs: [a]
    set: {fake.value: "${v}"}
  c:
    program: triax-fake-stage
    inputs: [b]
    config: {fake: {value: 5}}
  d:
    program: triax-fake-stage
    config: {fake: {value: 7}}
)";

TEST_F(SlurmClusterTest, APipelineThroughSlurmEqualsALocalRun) {
  write("slurm/pipe.yaml", kClusterPipeline);
  write("local/pipe.yaml", kClusterPipeline);
  ASSERT_EQ(triax("run slurm/pipe.yaml --executor slurm --wait --store s1"), 0) << err_;
  EXPECT_TRUE(contains(err_, "submitted a as job ")) << err_;
  EXPECT_TRUE(contains(err_, "5 ran, 0 fresh, 0 failed, 0 blocked")) << err_;
  ASSERT_EQ(triax("status slurm/pipe.yaml --store s1"), 0) << err_;
  EXPECT_TRUE(contains(out_, "5 of 5 runs fresh")) << out_;
  EXPECT_TRUE(contains(out_, "c       fresh; job ")) << out_;
  ASSERT_EQ(triax("run local/pipe.yaml --store s2"), 0) << err_;
  EXPECT_EQ(read_text(file("slurm/pipe.lock")), read_text(file("local/pipe.lock")));
  EXPECT_FALSE(read_text(file("slurm/pipe.lock")).empty());
  // A second submission finds everything fresh and submits nothing.
  ASSERT_EQ(triax("run slurm/pipe.yaml --executor slurm --wait --store s1"), 0) << err_;
  EXPECT_TRUE(contains(err_, "submitted 0 job(s), 5 run(s) fresh")) << err_;
  EXPECT_TRUE(contains(err_, "0 ran, 5 fresh, 0 failed, 0 blocked")) << err_;
}

TEST_F(SlurmClusterTest, AKilledJobCancelsItsDependentsAndARerunSubmitsOnlyThem) {
  std::string text = kClusterPipeline;
  text.replace(text.find("    set: {fake.value: \"${v}\"}"), std::string("    set: {fake.value: \"${v}\"}").size(),
               "    set: {fake.value: \"${v}\", fake.sleep_seconds: 6}");
  write("pipe.yaml", text);
  ASSERT_EQ(triax("run pipe.yaml --executor slurm --store s"), 0) << err_;
  EXPECT_TRUE(contains(err_, "follow them with: triax status pipe.yaml")) << err_;
  const JobsFile submitted = jobs("s", "pipe");
  ASSERT_EQ(submitted.jobs.size(), 5u);
  const std::string b2 = submitted.find("b[v=2]")->job_id;
  // A second submission while they run is refused.
  EXPECT_EQ(triax("run pipe.yaml --executor slurm --store s"), 1);
  EXPECT_TRUE(contains(err_, "still pending or running")) << err_;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (squeue_state(b2) != "RUNNING" && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_EQ(squeue_state(b2), "RUNNING");
  std::this_thread::sleep_for(std::chrono::seconds(1));  // the program runs
  int code = 0;
  shell_output("scancel " + b2, &code);
  ASSERT_EQ(code, 0);
  // Wait for every job to end.
  for (;;) {
    bool live = false;
    for (const SubmittedJob& job : submitted.jobs) live = live || is_live(squeue_state(job.job_id));
    if (!live || std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  }
  ASSERT_EQ(triax("status pipe.yaml --store s"), 0) << err_;
  EXPECT_TRUE(contains(out_, "b[v=2]  missing; job " + b2 + " CANCELLED")) << out_;
  EXPECT_TRUE(contains(out_, "c       cancelled: input b[v=2] failed; job " + submitted.find("c")->job_id +
                                 " CANCELLED(dependency)"))
      << out_;
  EXPECT_TRUE(contains(out_, "b[v=3]  fresh; job ")) << out_;
  EXPECT_TRUE(contains(out_, "d       fresh; job ")) << out_;
  EXPECT_TRUE(contains(out_, "3 of 5 runs fresh")) << out_;
  // Nothing half-written: the killed run left no run directory behind.
  EXPECT_TRUE(!fs::exists(file("s/tmp")) || fs::is_empty(file("s/tmp")))
      << (fs::exists(file("s/tmp")) ? fs::directory_iterator(file("s/tmp"))->path().string() : "");

  ASSERT_EQ(triax("run pipe.yaml --executor slurm --wait --store s"), 0) << err_;
  const JobsFile rerun = jobs("s", "pipe");
  std::vector<std::string> runs;
  for (const SubmittedJob& job : rerun.jobs) runs.push_back(job.run_id);
  EXPECT_EQ(runs, (Ids{"b[v=2]", "c"})) << err_;
  EXPECT_TRUE(contains(err_, "2 ran, 3 fresh, 0 failed, 0 blocked")) << err_;
  ASSERT_EQ(triax("status pipe.yaml --store s"), 0);
  EXPECT_TRUE(contains(out_, "5 of 5 runs fresh")) << out_;
}

// A measurement, not a test (timings do not belong in the suite): run it on
// purpose with
//   build/bin/pipeline_test --gtest_also_run_disabled_tests --gtest_filter='*PerRunOverhead*'
TEST_F(SlurmClusterTest, DISABLED_PerRunOverheadOfSlurmAgainstALocalRun) {
  const int n = 16;
  std::string values;
  for (int k = 1; k <= n; ++k) values += (k > 1 ? ", " : "") + std::to_string(k);
  const std::string text = "stages:\n  t:\n    program: triax-fake-stage\n    foreach: {v: [" + values +
                           "]}\n    set: {fake.value: \"${v}\"}\n";
  write("slurm/many.yaml", text);
  write("local/many.yaml", text);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ASSERT_EQ(triax("run local/many.yaml --store s2 -j 2"), 0) << err_;
  const auto t1 = Clock::now();
  ASSERT_EQ(triax("run slurm/many.yaml --executor slurm --wait --store s1"), 0) << err_;
  const auto t2 = Clock::now();
  const double local = std::chrono::duration<double>(t1 - t0).count();
  const double slurm = std::chrono::duration<double>(t2 - t1).count();
  std::printf("[ overhead ] %d trivial runs: local (-j 2) %.2f s, SLURM (--wait) %.2f s: %.3f s per run\n", n, local,
              slurm, (slurm - local) / n);
  EXPECT_EQ(read_text(file("slurm/many.lock")), read_text(file("local/many.lock")));
}

}  // namespace
}  // namespace triax::pipeline::testing
