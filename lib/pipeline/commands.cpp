#include "pipeline/commands.hpp"

#include <algorithm>
#include <map>

#include "pipeline/executor.hpp"
#include "pipeline/golden.hpp"
#include "pipeline/launcher.hpp"
#include "pipeline/lock_file.hpp"
#include "pipeline/slurm_client.hpp"
#include "pipeline/slurm_submit.hpp"
#include "pipeline/status.hpp"
#include "pipeline/store.hpp"
#include "pipeline/store_lock.hpp"

namespace triax::pipeline {
namespace {

std::vector<std::string> every_run(const Plan& plan) { return runs_for_targets(plan, {}); }

}  // namespace

Workspace default_workspace(const std::string& store_option) {
  return {store_option.empty() ? default_store_root() : Store(store_option).root(),
          ProgramLookup::beside_executable_then_path()};
}

int run_pipeline(const Plan& plan, const Workspace& workspace, int jobs, const std::vector<std::string>& targets,
                 std::ostream& log) {
  const std::vector<std::string> ids = runs_for_targets(plan, targets);
  const Store store(workspace.store_root);
  ProgramIdentities programs(workspace.programs);
  const StoreLock lock(store.root());  // StoreBusy (exit 1) if another runner has it
  ExecutionSettings settings;
  settings.jobs = std::max(1, jobs);
  settings.threads_per_run = threads_per_run(settings.jobs);
  settings.progress = [&](const std::string& line) { log << line << std::endl; };
  ExecutionSummary summary;
  {
    ProcessLauncher launcher;  // blocks SIGINT and SIGTERM until every program has ended
    summary = execute(plan, ids, store, lock_path_for(plan), programs, launcher, settings);
  }
  log << summary_text(summary) << std::endl;
  if (summary.interrupted) return 130;
  return summary.count(Outcome::failed) + summary.count(Outcome::blocked) > 0 ? 1 : 0;
}

int show_status(const Plan& plan, const Workspace& workspace, std::ostream& out, SlurmClient* slurm, bool in_full) {
  const Store store(workspace.store_root);
  ProgramIdentities programs(workspace.programs);
  const std::vector<RunStatus> statuses =
      survey(plan, every_run(plan), store, read_lock_file(lock_path_for(plan)), programs);
  std::map<std::string, std::string> jobs;
  if (!read_jobs_file(jobs_path(plan, store)).jobs.empty()) {
    ProcessCommandRunner runner;
    SlurmClient real(runner);
    jobs = job_status_lines(plan, workspace, statuses, slurm != nullptr ? *slurm : real);
  }
  std::size_t width = 0;
  for (const RunStatus& s : statuses) width = std::max(width, s.id.size());
  std::size_t fresh = 0;
  for (const RunStatus& s : statuses) {
    std::string id = s.id;
    id.resize(width, ' ');
    const auto job = jobs.find(s.id);
    out << id << "  " << (job != jobs.end() ? job->second : describe(s, in_full)) << "\n";
    fresh += s.state == RunState::fresh ? 1 : 0;
  }
  out << fresh << " of " << statuses.size() << " runs fresh (store " << store.root() << ", lock file "
      << lock_path_for(plan) << ")\n";
  return 0;
}

int check_pipeline(const Plan& plan, const Workspace& workspace, std::ostream& out) {
  const Store store(workspace.store_root);
  ProgramIdentities programs(workspace.programs);
  const std::vector<RunStatus> statuses =
      survey(plan, every_run(plan), store, read_lock_file(lock_path_for(plan)), programs);
  const CheckReport report = check_golden(plan, statuses, store, read_golden_file(plan.golden_file));
  out << "golden file " << plan.golden_file << "\n" << check_table(report);
  return report.passed() ? 0 : 1;
}

int bless_pipeline(const Plan& plan, const Workspace& workspace, const std::vector<std::string>& targets,
                   std::ostream& out) {
  const Store store(workspace.store_root);
  const StoreLock lock(store.root());  // StoreBusy (exit 1) if another runner has it
  ProgramIdentities programs(workspace.programs);
  const std::vector<std::string> ids = runs_for_targets(plan, targets);
  const std::vector<RunStatus> statuses = survey(plan, ids, store, read_lock_file(lock_path_for(plan)), programs);
  // Only the targets' own runs are blessed, not every input they read.
  std::vector<RunStatus> blessed;
  for (const RunStatus& s : statuses) {
    const PlannedRun& run = plan.run(s.id);
    const bool targeted = targets.empty() || std::find(targets.begin(), targets.end(), run.id) != targets.end() ||
                          std::find(targets.begin(), targets.end(), run.stage) != targets.end();
    if (targeted) blessed.push_back(s);
  }
  const BlessResult result = bless_golden(plan, blessed, store, read_golden_file(plan.golden_file), targets.empty());
  write_golden_file(plan.golden_file, result.golden);
  out << "blessed " << blessed.size() << " run(s) into " << plan.golden_file << "\n";
  for (const std::string& change : result.changes) out << "  " << change << "\n";
  return 0;
}

}  // namespace triax::pipeline
