#pragma once
// triax-bench behind its main: particle-steps per second of the engine
// (README, "triax-bench"). Makes the specimen (untimed) or imports spheres,
// then times only the stepping of the case (a packing at rest, a pack's
// frictionless creep, a drained shear), and prints `key: value` lines
// ending with state_hash and particle_steps_per_second.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triax::stage {

struct BenchOptions {
  std::string case_name = "mono";     // --case mono | binary (at rest) | pack | shear
  std::string mixture = "binary";     // --mixture mono | binary: the spheres of --case pack and shear
  std::optional<double> strain_rate_per_s;  // --strain-rate-per-s (--case shear): default Table 4's at the pressure
  std::int64_t particles = 10000;     // --particles: about this many
  std::uint64_t steps = 3000;         // --steps: timed
  std::uint64_t seed = 1;             // --seed: placement
  int threads = 0;                    // --threads, 0 = all cores
  double pressure_kpa = 100.0;        // --pressure-kpa: packing and holding
  std::optional<std::string> config_path, import_csv, export_csv, box;  // --config, --import-csv, --export-csv, --box
  bool keep_file_order = false;       // --keep-file-order (with --import-csv)
  bool against_independent_copies = false;  // --against-independent-copies
  std::vector<std::string> sets;      // --set KEY=VALUE (material.*, numerics.*)
};

// 0; InputError for bad options (a box that is not six numbers, an import
// without a box).
int run_bench_stage(const BenchOptions& options);

}  // namespace triax::stage
