// triax: the pipeline runner (lib/pipeline/commands.hpp; README "The
// pipeline (triax)"). This main only parses options.
#include <CLI/CLI.hpp>

#include <iostream>

#include "io/program.hpp"
#include "pipeline/commands.hpp"
#include "pipeline/plan.hpp"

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
  run->add_option("-j,--jobs", jobs, "runs at once")->check(CLI::Range(1, 1024));
  CLI::App* status = app.add_subcommand("status", "say for each run whether it is fresh, and if not why");
  add_common(status, true);
  CLI::App* check = app.add_subcommand("check", "compare the store's outputs with the golden file");
  add_common(check, true);
  CLI::App* bless = app.add_subcommand("bless", "write the store's outputs into the golden file");
  add_common(bless, true);
  bless->add_option("TARGET", targets, "stage names or run ids to bless (default: all)");
  CLI::App* graph = app.add_subcommand("graph", "print the runs and their inputs as Graphviz DOT");
  add_common(graph, false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return triax::io::run_program("triax", [&] {
    const pipeline::Plan plan = pipeline::load_plan(file);
    if (graph->parsed()) {
      std::cout << pipeline::plan_dot(plan);
      return 0;
    }
    const pipeline::Workspace workspace = pipeline::default_workspace(store);
    if (run->parsed()) return pipeline::run_pipeline(plan, workspace, jobs, targets, std::cerr);
    if (status->parsed()) return pipeline::show_status(plan, workspace, std::cout);
    if (check->parsed()) return pipeline::check_pipeline(plan, workspace, std::cout);
    return pipeline::bless_pipeline(plan, workspace, targets, std::cout);
  });
}
