// triax-micro: coordination, rattlers, void ratios and sub-network stresses
// of specimen states (lib/stage/micro_stage.hpp).
#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include "core/run_program.hpp"
#include "stage/micro_stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"triax-micro: fabric and sub-network stresses of specimen states"};
  triax::stage::StageOptions options;
  triax::stage::add_stage_options(app, options, "state files, consolidation or shear artifacts (every state in each)",
                                  /*resumable=*/false);
  return triax::stage::parse_and_run(app, argc, argv, [&] {
    return triax::core::run_program("triax-micro", [&] { return triax::stage::run_micro_stage(options); });
  });
}
