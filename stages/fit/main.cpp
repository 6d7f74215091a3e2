// triax-fit: Eqs. 9 and 10 fitted to the peaks of shear tests or a CSV of
// peaks (lib/stage/fit_stage.hpp).
#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include "core/run_program.hpp"
#include "stage/fit_stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"triax-fit: the failure criteria (Eqs. 9 and 10) fitted to peak stress ratios"};
  triax::stage::StageOptions options;
  triax::stage::add_stage_options(app, options, "shear artifact or CSV of peaks (repeatable)", /*resumable=*/false);
  return triax::stage::parse_and_run(app, argc, argv, [&] {
    return triax::core::run_program("triax-fit", [&] { return triax::stage::run_fit_stage(options); });
  });
}
