// triax-consolidate: restore friction and raise the isotropic stress of a
// packed specimen through the confining pressures, keeping an equilibrated
// state at each (lib/stage/consolidate_stage.hpp).
#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include "core/run_program.hpp"
#include "stage/consolidate_stage.hpp"

int main(int argc, char** argv) {
  triax::stage::StageOptions options;
  CLI::App app{"triax-consolidate: the consolidation path of a specimen and a state at every confining pressure"};
  triax::stage::add_stage_options(app, options, "the specimen state to consolidate (e.g. triax-pack's output)");
  return triax::stage::parse_and_run(app, argc, argv, [&] {
    return triax::core::run_program("triax-consolidate", [&] { return triax::stage::run_consolidate_stage(options); });
  });
}
