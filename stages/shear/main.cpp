// triax-shear: drained triaxial compression of a consolidated state
// (lib/stage/shear_stage.hpp).
#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include "core/run_program.hpp"
#include "stage/shear_stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"triax-shear: drained triaxial compression of a consolidated state (exit 3: stopped, resumable)"};
  triax::stage::StageOptions options;
  triax::stage::add_stage_options(app, options, "consolidation artifact (states /states/<Pa>) or a single state file");
  return triax::stage::parse_and_run(app, argc, argv, [&] {
    return triax::core::run_program("triax-shear", [&] { return triax::stage::run_shear_stage(options); });
  });
}
