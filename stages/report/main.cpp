// triax-report: the study's figures and a report beside the paper's numbers
// (lib/stage/report_stage.hpp).
#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include "core/run_program.hpp"
#include "stage/report_stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"triax-report: the study's figures regenerated, and a page setting this run beside the paper"};
  triax::stage::StageOptions options;
  triax::stage::add_stage_options(app, options, "artifacts of pack, consolidate, shear, micro and fit (any order)",
                                  /*resumable=*/false);
  return triax::stage::parse_and_run(app, argc, argv, [&] {
    return triax::core::run_program("triax-report", [&] { return triax::stage::run_report_stage(options); });
  });
}
