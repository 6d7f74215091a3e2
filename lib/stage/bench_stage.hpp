#pragma once
// triax-bench behind its main: particle-steps per second of the engine on a
// dense confined packing (README, "triax-bench"). Packs the case (untimed)
// or imports spheres, then times only the stepping, and prints `key: value`
// lines ending with state_hash and particle_steps_per_second.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triax::stage {

struct BenchOptions {
  std::string case_name = "mono";     // --case mono | binary
  std::int64_t particles = 10000;     // --particles: about this many
  std::uint64_t steps = 3000;         // --steps: timed
  std::uint64_t seed = 1;             // --seed: placement
  int threads = 0;                    // --threads, 0 = all cores
  double pressure_kpa = 100.0;        // --pressure-kpa: packing and holding
  std::optional<std::string> config_path, import_csv, export_csv, box;  // --config, --import-csv, --export-csv, --box
  bool keep_file_order = false;       // --keep-file-order (with --import-csv)
  std::vector<std::string> sets;      // --set KEY=VALUE (material.*, numerics.*)
};

// 0; InputError for bad options (a box that is not six numbers, an import
// without a box).
int run_bench_stage(const BenchOptions& options);

}  // namespace triax::stage
