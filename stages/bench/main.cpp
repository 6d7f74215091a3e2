// triax-bench: particle-steps per second of the engine on a dense confined
// packing (lib/stage/bench_stage.hpp). This main only parses options.
#include <CLI/CLI.hpp>

#include "common/stage_cli.hpp"
#include "core/run_program.hpp"
#include "stage/bench_stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"triax-bench: throughput of the DEM engine on a packing at rest, a pack's creep or a drained shear, at 100 kPa"};
  triax::stage::BenchOptions o;
  app.add_option("--case", o.case_name,
                 "mono (equal spheres) or binary (size ratio 4, 20 % fines): a dense packing at rest; pack: the "
                 "frictionless creep of a servo compression once the walls reach the pressure; shear: a drained shear "
                 "of the packing at rest")
      ->check(CLI::IsMember({"mono", "binary", "pack", "shear"}));
  app.add_option("--mixture", o.mixture, "with --case pack or shear: mono or binary (the default)")
      ->check(CLI::IsMember({"mono", "binary"}));
  app.add_option("--strain-rate-per-s", o.strain_rate_per_s,
                 "with --case shear: axial strain rate, 1/s (default: the study's Table 4 rate at the pressure)")
      ->check(CLI::PositiveNumber);
  app.add_option("--particles", o.particles, "about this many particles")->check(CLI::Range(2, 100000000));
  app.add_option("--steps", o.steps, "timed steps")->check(CLI::Range(1, 1000000000));
  app.add_option("--threads", o.threads, "OpenMP threads, 0 = all cores")->check(CLI::Range(0, 4096));
  app.add_option("--pressure-kpa", o.pressure_kpa, "packing and holding pressure, kPa")->check(CLI::Range(0.001, 1e6));
  app.add_option("--seed", o.seed, "placement seed");
  app.add_option("--import-csv", o.import_csv, "step these spheres (columns x,y,z,r in m) instead of packing");
  app.add_option("--box", o.box, "with --import-csv: wall planes xmin,xmax,ymin,ymax,zmin,zmax in m");
  app.add_option("--export-csv", o.export_csv, "write the packed spheres (to reuse, or to feed other codes)");
  app.add_flag("--keep-file-order", o.keep_file_order,
               "with --import-csv: step the spheres in the file's order, not renumbered along a Z-order curve as "
               "triax-pack does (to measure what the order costs)");
  app.add_flag("--against-independent-copies", o.against_independent_copies,
               "then time as many independent one-thread copies of the same work as there are threads, all at "
               "once in this process, and print the run's rate over theirs: its efficiency against this "
               "machine's ceiling at this moment");
  app.add_option("--config", o.config_path, "YAML configuration (material.*, numerics.*)");
  app.add_option("--set", o.sets, "KEY=VALUE override, repeatable");
  return triax::stage::parse_and_run(app, argc, argv, [&] {
    return triax::core::run_program("triax-bench", [&] { return triax::stage::run_bench_stage(o); });
  });
}
