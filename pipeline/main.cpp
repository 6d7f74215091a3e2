// triax: the pipeline runner (lib/pipeline/commands.hpp; README "The
// pipeline (triax)"). This main only parses options.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "core/run_program.hpp"
#include "pipeline/commands.hpp"
#include "pipeline/job.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/show_run.hpp"
#include "pipeline/slurm_client.hpp"
#include "pipeline/slurm_submit.hpp"
#include "pipeline/status.hpp"

namespace {

// The absolute path of this executable, for the job scripts.
std::string this_executable(const char* argv0) {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) return self.string();
  return std::filesystem::absolute(argv0).string();
}

}  // namespace

int main(int argc, char** argv) {
  namespace pipeline = triax::pipeline;
  CLI::App app{"triax: run a pipeline of stage programs with hashed artifacts, explain what is stale, and check "
               "outputs against golden references"};
  app.require_subcommand(1);
  std::string file, store;
  std::vector<std::string> targets;
  int jobs = 1;
  const auto add_common = [&](CLI::App* command, bool with_store) {
    command->add_option("FILE", file, "the pipeline file (YAML)")->required();
    if (with_store)
      command->add_option("--store", store, "the store directory (default: $TRIAX_STORE, else ./.triax)");
  };
  CLI::App* run = app.add_subcommand("run", "run every run that is missing or stale (a failed run stops only its "
                                            "dependents)");
  add_common(run, true);
  run->add_option("TARGET", targets, "stage names or run ids to bring up to date (default: all)");
  run->add_option("-j,--jobs", jobs, "runs at once (local executor; ignored with --executor slurm)")
      ->check(CLI::Range(1, 1024));
  std::string executor = "local";
  pipeline::SlurmSettings slurm;
  run->add_option("--executor", executor,
                  "local: run the programs here (default); slurm: submit each run that is not fresh as a SLURM "
                  "job (sbatch) depending on its inputs' jobs, and return (or --wait)")
      ->check(CLI::IsMember({"local", "slurm"}));
  run->add_option("--partition", slurm.partition, "slurm: sbatch --partition");
  run->add_option("--account", slurm.account, "slurm: sbatch --account");
  run->add_option("--slurm-opt", slurm.options, "slurm: KEY=VALUE, given to sbatch as --KEY=VALUE (repeatable)")
      ->check([](const std::string& option) {
        const auto equals = option.find('=');
        return equals == std::string::npos || equals == 0 || option.rfind("-", 0) == 0
                   ? std::string("expected KEY=VALUE such as qos=short, not " + option)
                   : std::string();
      })
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);  // one KEY=VALUE per --slurm-opt, not the targets
  run->add_flag("--wait", slurm.wait,
                "slurm: wait until every job ended, printing state changes, then summarise (exit 0 only if every "
                "run is fresh); nothing is cancelled");
  CLI::App* status = app.add_subcommand("status", "say for each run whether it is fresh, and if not why");
  add_common(status, true);
  bool in_full = false;
  status->add_flag("-v,--verbose", in_full,
                   "name every run of a long list (a report's 57 changed inputs), not the first " +
                       std::to_string(pipeline::kListedRuns) + " and a count");
  CLI::App* check = app.add_subcommand("check", "compare the store's outputs with the golden file");
  add_common(check, true);
  CLI::App* bless = app.add_subcommand("bless", "write the store's outputs into the golden file");
  add_common(bless, true);
  bless->add_option("TARGET", targets, "stage names or run ids to bless (default: all)");
  std::string run_id;
  CLI::App* job = app.add_subcommand("job", "(used by SLURM jobs) run one run of the plan into the store, as "
                                            "`triax run --executor slurm` submits it");
  add_common(job, true);
  job->add_option("RUN_ID", run_id, "the run's id, e.g. shear[f=0.2,p=100]")->required();
  job->group("");  // hidden from --help: jobs run it, not people
  CLI::App* show = app.add_subcommand("show", "print what made one run: its program and version, key, output with "
                                              "its data hash, store folder and files, resolved configuration, and "
                                              "the same for each of its inputs, recursively");
  add_common(show, true);
  show->add_option("RUN_ID", run_id, "the run's id, e.g. shear[f=0.2,p=100] (`triax status FILE` lists them)")
      ->required();
  CLI::App* graph = app.add_subcommand("graph", "print the runs and their inputs as Graphviz DOT");
  add_common(graph, false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return triax::core::run_program("triax", [&] {
    const pipeline::Plan plan = pipeline::load_plan(file);
    if (graph->parsed()) {
      std::cout << pipeline::plan_dot(plan);
      return 0;
    }
    const pipeline::Workspace workspace = pipeline::default_workspace(store);
    if (run->parsed() && executor == "slurm") {
      if (jobs != 1) std::cerr << "triax: -j is ignored with --executor slurm (each run is one job)\n";
      slurm.triax_program = this_executable(argv[0]);
      pipeline::ProcessCommandRunner runner;
      pipeline::SlurmClient client(runner);
      return pipeline::submit_pipeline(plan, workspace, targets, slurm, client, std::cerr);
    }
    if (run->parsed()) return pipeline::run_pipeline(plan, workspace, jobs, targets, std::cerr);
    if (job->parsed()) return pipeline::run_job(plan, workspace, run_id, std::cerr);
    if (show->parsed()) return pipeline::show_run(plan, workspace, run_id, std::cout);
    if (status->parsed()) return pipeline::show_status(plan, workspace, std::cout, nullptr, in_full);
    if (check->parsed()) return pipeline::check_pipeline(plan, workspace, std::cout);
    return pipeline::bless_pipeline(plan, workspace, targets, std::cout);
  });
}
