// triax-pack: a binary specimen packed isotropically (lib/stage/pack_stage.hpp).
#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include "core/run_program.hpp"
#include "stage/pack_stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"triax-pack: place a binary specimen at random (or import spheres from a CSV) and servo all six walls "
               "to the packing pressure until equilibrium; writes the specimen state"};
  triax::stage::StageOptions options;
  triax::stage::add_stage_options(app, options, "");
  return triax::stage::parse_and_run(app, argc, argv, [&] {
    return triax::core::run_program("triax-pack", [&] { return triax::stage::run_pack_stage(options); });
  });
}
