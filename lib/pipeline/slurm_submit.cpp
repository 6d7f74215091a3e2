#include "pipeline/slurm_submit.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <set>
#include <thread>

#include "core/input_error.hpp"
#include "io/text_file.hpp"
#include "pipeline/lock_file.hpp"
#include "pipeline/store_lock.hpp"
#include "core/text.hpp"

namespace triax::pipeline {
namespace {

namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

// A word for /bin/sh: in single quotes, a quote as '\''.
std::string quoted(const std::string& word) {
  std::string text = "'";
  for (const char c : word) {
    if (c == '\'')
      text += "'\\''";
    else
      text += c;
  }
  text += "'";
  return text;
}

// Absolute, normal, without a trailing '/' ("." gives the current directory).
std::string absolute(const std::string& path) {
  fs::path normal = fs::absolute(path).lexically_normal();
  if (normal.filename().empty() && normal.has_relative_path()) normal = normal.parent_path();
  return normal.string();
}

std::string log_pattern(const Plan& plan, const PlannedRun& run, const Store& store) {
  return slurm_dir(plan, store) + "/" + run.id + ".%j.log";
}

std::string log_for(const Plan& plan, const PlannedRun& run, const Store& store, const std::string& job_id) {
  return slurm_dir(plan, store) + "/" + run.id + "." + job_id + ".log";
}

}  // namespace

const SubmittedJob* JobsFile::find(const std::string& run_id) const {
  for (const SubmittedJob& job : jobs)
    if (job.run_id == run_id) return &job;
  return nullptr;
}

std::string slurm_dir(const Plan& plan, const Store& store) { return store.root() + "/slurm/" + plan.name; }
std::string jobs_path(const Plan& plan, const Store& store) { return slurm_dir(plan, store) + "/jobs.yaml"; }

JobsFile read_jobs_file(const std::string& path) {
  JobsFile file;
  std::error_code error;
  if (!fs::exists(path, error)) return file;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    if (root["submitted"]) file.submitted = root["submitted"].as<std::string>();
    for (const YAML::Node& entry : root["jobs"]) {
      SubmittedJob job;
      job.run_id = entry["run"].as<std::string>();
      job.job_id = entry["job"].as<std::string>();
      if (entry["submitted"]) job.submitted = entry["submitted"].as<std::string>();
      if (entry["log"]) job.log = entry["log"].as<std::string>();
      for (const YAML::Node& input : entry["inputs"]) job.inputs.push_back(input.as<std::string>());
      file.jobs.push_back(std::move(job));
    }
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": not a jobs file: " + e.what());
  }
  return file;
}

void write_jobs_file(const std::string& path, const JobsFile& jobs) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "submitted" << YAML::Value << jobs.submitted;
  out << YAML::Key << "jobs" << YAML::Value << YAML::BeginSeq;
  for (const SubmittedJob& job : jobs.jobs) {
    out << YAML::BeginMap;
    out << YAML::Key << "run" << YAML::Value << job.run_id;
    out << YAML::Key << "job" << YAML::Value << YAML::DoubleQuoted << job.job_id;
    out << YAML::Key << "submitted" << YAML::Value << job.submitted;
    out << YAML::Key << "log" << YAML::Value << job.log;
    out << YAML::Key << "inputs" << YAML::Value << YAML::Flow << job.inputs;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  fs::create_directories(fs::path(path).parent_path());
  io::write_text_atomically(path, std::string(out.c_str()) + "\n");
}

std::vector<std::string> sbatch_arguments(const Plan& plan, const PlannedRun& run, const Store& store,
                                          const std::vector<std::string>& dependency_jobs,
                                          const SlurmSettings& settings) {
  std::vector<std::string> words;
  std::string name = "--job-name=triax:";
  name += plan.name;
  name += ":";
  name += run.id;
  words.push_back(name);
  words.push_back("--output=" + log_pattern(plan, run, store));
  words.push_back("--chdir=" + absolute(plan.directory));
  if (!dependency_jobs.empty()) words.push_back("--dependency=afterok:" + core::joined(dependency_jobs, ":"));
  words.push_back("--kill-on-invalid-dep=yes");
  if (run.resources.cpus > 0) words.push_back("--cpus-per-task=" + std::to_string(run.resources.cpus));
  if (!run.resources.memory.empty()) words.push_back("--mem=" + run.resources.memory);
  if (!run.resources.time.empty()) words.push_back("--time=" + run.resources.time);
  if (!settings.partition.empty()) words.push_back("--partition=" + settings.partition);
  if (!settings.account.empty()) words.push_back("--account=" + settings.account);
  for (const std::string& option : settings.options) words.push_back("--" + option);
  return words;
}

std::string job_script(const Plan& plan, const PlannedRun& run, const Store& store, const SlurmSettings& settings) {
  std::string script = "#!/bin/sh\n# triax: run ";
  script += run.id;
  script += " of ";
  script += plan.name;
  script += " (triax run --executor slurm)\n";
  script += "exec " + quoted(settings.triax_program) + " job " + quoted(absolute(plan.file)) + " " + quoted(run.id) +
            " --store " + quoted(store.root()) + "\n";
  return script;
}

std::string JobView::state_text() const {
  if (!failed_input.empty()) return "CANCELLED(dependency)";
  std::string text = slurm.state;
  if (!slurm.reason.empty() && !completed) text += " (" + slurm.reason + ")";
  if (ended && !completed && !slurm.exit_code.empty() && slurm.exit_code != "0:0")
    text += " exit " + slurm.exit_code;
  return text;
}

std::vector<JobView> view_jobs(const Plan& plan, const JobsFile& jobs, const Workspace& workspace,
                               SlurmClient& slurm) {
  std::vector<std::string> ids;
  for (const SubmittedJob& job : jobs.jobs) ids.push_back(job.job_id);
  const std::map<std::string, JobState> states = slurm.states(ids);
  // Jobs SLURM forgot: the store says whether their run was published.
  std::map<std::string, RunStatus> by_store;
  bool forgotten = false;
  for (const SubmittedJob& job : jobs.jobs) forgotten = forgotten || states.count(job.job_id) == 0;
  if (forgotten) {
    const Store store(workspace.store_root);
    ProgramIdentities programs(workspace.programs);
    for (RunStatus& s : survey(plan, runs_for_targets(plan, {}), store, read_lock_file(lock_path_for(plan)), programs))
      by_store[s.id] = std::move(s);
  }
  std::vector<JobView> views;
  std::map<std::string, const JobView*> by_run;
  views.reserve(jobs.jobs.size());
  for (const SubmittedJob& job : jobs.jobs) {
    JobView view;
    view.job = job;
    if (const auto found = states.find(job.job_id); found != states.end()) {
      view.slurm = found->second;
    } else {
      const auto status = by_store.find(job.run_id);
      const RunState state = status == by_store.end() ? RunState::missing : status->second.state;
      view.slurm.state = state == RunState::fresh ? "COMPLETED" : state == RunState::failed ? "FAILED" : "UNKNOWN";
    }
    view.ended = !is_live(view.slurm.state);
    view.completed = view.slurm.state == "COMPLETED";
    if (view.ended && !view.completed) {
      for (const std::string& input : job.inputs) {
        const auto other = by_run.find(input);
        // An input SLURM and the store know nothing of is no evidence.
        if (other == by_run.end() || !other->second->ended || other->second->completed ||
            other->second->slurm.state == "UNKNOWN")
          continue;
        view.failed_input = input;
        view.failed_input_state = other->second->state_text();
        break;
      }
    }
    views.push_back(view);
    by_run[job.run_id] = &views.back();
  }
  return views;
}

namespace {

// The jobs of the latest submission that are still pending or running.
std::vector<JobView> live_jobs(const Plan& plan, const Workspace& workspace, SlurmClient& slurm) {
  const JobsFile previous = read_jobs_file(jobs_path(plan, Store(workspace.store_root)));
  std::vector<JobView> live;
  if (previous.jobs.empty()) return live;
  for (const JobView& view : view_jobs(plan, previous, workspace, slurm))
    if (!view.ended) live.push_back(view);
  return live;
}

std::string cancelled_text(const JobView& view) {
  return "cancelled: input " + view.failed_input +
         (view.failed_input_state == "CANCELLED(dependency)" ? " was cancelled" : " failed");
}

// After --wait: the local executor's kind of summary.
ExecutionSummary wait_summary(const Plan& plan, const std::vector<std::string>& ids,
                              const std::vector<std::string>& fresh, const std::vector<JobView>& views,
                              const Workspace& workspace) {
  const Store store(workspace.store_root);
  ProgramIdentities programs(workspace.programs);
  std::map<std::string, RunStatus> now;
  for (RunStatus& s : survey(plan, ids, store, read_lock_file(lock_path_for(plan)), programs))
    now[s.id] = std::move(s);
  std::map<std::string, const JobView*> by_run;
  for (const JobView& view : views) by_run[view.job.run_id] = &view;
  ExecutionSummary summary;
  for (const std::string& id : ids) {
    const auto view = by_run.find(id);
    if (view == by_run.end()) {
      if (std::find(fresh.begin(), fresh.end(), id) != fresh.end())
        summary.runs.push_back({id, Outcome::fresh, now[id].key.key, "", "", 0.0});
      continue;
    }
    const JobView& v = *view->second;
    const RunStatus& status = now[id];
    if (v.completed && status.state == RunState::fresh) {
      summary.runs.push_back({id, Outcome::ran, status.key.key, "job " + v.job.job_id, v.job.log, 0.0});
    } else if (!v.failed_input.empty()) {
      summary.runs.push_back({id, Outcome::blocked, "", cancelled_text(v) + ", job " + v.job.job_id, v.job.log, 0.0});
    } else {
      const std::string why = v.completed ? "job " + v.job.job_id + " COMPLETED but the run is not fresh: " + describe(status)
                                          : "job " + v.job.job_id + " " + v.state_text();
      summary.runs.push_back({id, Outcome::failed, status.key.key, why, v.job.log, 0.0});
    }
  }
  return summary;
}

}  // namespace

int submit_pipeline(const Plan& plan, const Workspace& workspace, const std::vector<std::string>& targets,
                    const SlurmSettings& settings, SlurmClient& slurm, std::ostream& log) {
  const std::vector<std::string> ids = runs_for_targets(plan, targets);
  const Store store(workspace.store_root);
  JobsFile submission;
  std::vector<std::string> fresh;
  {
    const StoreLock lock(store.root());  // StoreBusy (exit 1) while anything else uses the store
    const std::vector<JobView> live = live_jobs(plan, workspace, slurm);
    if (!live.empty()) {
      std::string list;
      for (const JobView& view : live) {
        if (!list.empty()) list += ", ";
        list += view.job.run_id + " (job " + view.job.job_id + " " + view.slurm.state + ")";
      }
      log << "triax: not submitting: " << live.size() << " job(s) of an earlier submission of " << plan.name
          << " are still pending or running: " << list << "; wait for them (triax status " << plan.file
          << ") or scancel them\n";
      return 1;
    }
    ProgramIdentities programs(workspace.programs);
    const std::vector<RunStatus> statuses = survey(plan, ids, store, read_lock_file(lock_path_for(plan)), programs);
    for (const std::string& id : ids) programs.of(plan.run(id).program);  // every program found before submitting
    fs::create_directories(slurm_dir(plan, store));
    submission.submitted = utc_now();
    std::map<std::string, std::string> job_of;
    try {
      for (const RunStatus& status : statuses) {
        const PlannedRun& run = plan.run(status.id);
        if (status.state == RunState::fresh) {
          fresh.push_back(run.id);
          log << run.id << " fresh\n";
          continue;
        }
        SubmittedJob job;
        job.run_id = run.id;
        std::vector<std::string> dependencies;
        for (const std::string& input : run.inputs) {
          const auto submitted = job_of.find(input);
          if (submitted == job_of.end()) continue;
          if (std::find(job.inputs.begin(), job.inputs.end(), input) != job.inputs.end()) continue;
          job.inputs.push_back(input);
          dependencies.push_back(submitted->second);
        }
        job.job_id = slurm.submit(sbatch_arguments(plan, run, store, dependencies, settings),
                                  job_script(plan, run, store, settings));
        job.submitted = utc_now();
        job.log = log_for(plan, run, store, job.job_id);
        job_of[run.id] = job.job_id;
        log << "submitted " << run.id << " as job " << job.job_id << " (" << describe(status) << "), log: " << job.log
            << "\n";
        submission.jobs.push_back(std::move(job));
      }
    } catch (const SlurmError& e) {
      // Nothing half-submitted: what went in is taken back.
      std::vector<std::string> submitted;
      for (const SubmittedJob& job : submission.jobs) submitted.push_back(job.job_id);
      log << "triax: " << e.what() << "\n";
      if (!submitted.empty()) {
        log << "triax: cancelling the " << submitted.size() << " job(s) submitted so far: " << core::joined(submitted, " ")
            << "\n";
        try {
          slurm.cancel(submitted);
        } catch (const SlurmError& cancel) {
          log << "triax: " << cancel.what() << "\n";
        }
      }
      return 1;
    }
    write_jobs_file(jobs_path(plan, store), submission);
  }  // the store lock is released: the jobs take it shared
  log << "submitted " << submission.jobs.size() << " job(s), " << fresh.size() << " run(s) fresh; jobs in "
      << jobs_path(plan, store) << "\n";
  if (!settings.wait) {
    if (!submission.jobs.empty()) log << "follow them with: triax status " << plan.file << "\n";
    return 0;
  }
  std::map<std::string, std::string> shown;  // run id -> last state printed
  std::vector<JobView> views;
  for (;;) {
    views = view_jobs(plan, submission, workspace, slurm);
    bool live = false;
    for (const JobView& view : views) {
      live = live || !view.ended;
      const std::string text = view.state_text();
      if (shown[view.job.run_id] == text) continue;
      shown[view.job.run_id] = text;
      log << "job " << view.job.job_id << " " << view.job.run_id << ": " << text
          << (view.failed_input.empty() ? "" : " (" + cancelled_text(view) + ")") << "\n";
    }
    if (!live) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(settings.poll_seconds));
  }
  const ExecutionSummary summary = wait_summary(plan, ids, fresh, views, workspace);
  log << summary_text(summary) << "\n";
  return summary.count(Outcome::failed) + summary.count(Outcome::blocked) > 0 ? 1 : 0;
}

std::map<std::string, std::string> job_status_lines(const Plan& plan, const Workspace& workspace,
                                                    const std::vector<RunStatus>& statuses, SlurmClient& slurm) {
  std::map<std::string, std::string> lines;
  const JobsFile jobs = read_jobs_file(jobs_path(plan, Store(workspace.store_root)));
  if (jobs.jobs.empty()) return lines;
  std::map<std::string, const RunStatus*> by_id;
  for (const RunStatus& s : statuses) by_id[s.id] = &s;
  for (const JobView& view : view_jobs(plan, jobs, workspace, slurm)) {
    const auto status = by_id.find(view.job.run_id);
    if (status == by_id.end()) continue;
    const std::string what = !view.failed_input.empty() && status->second->state != RunState::fresh
                                 ? cancelled_text(view)
                                 : describe(*status->second);
    lines[view.job.run_id] = what + "; job " + view.job.job_id + " " + view.state_text() + ", log: " + view.job.log;
  }
  return lines;
}

}  // namespace triax::pipeline
