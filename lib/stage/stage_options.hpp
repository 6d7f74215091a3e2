#pragma once
// What every stage executable's command line gives its lib/stage function
// (INTERFACES.md, "Every program"). The mains fill it with CLI11
// (stages/common/stage_cli.hpp); tests fill it directly.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "protocols/resumable.hpp"

namespace triax::stage {

struct StageOptions {
  std::optional<std::string> config_path;  // --config FILE (YAML); none: the documented defaults
  std::vector<std::string> sets;           // --set KEY=VALUE, in order
  std::vector<std::string> inputs;         // --in FILE (repeatable where a stage takes several)
  std::string out;                         // --out FILE
  int threads = 0;                         // --threads N, 0 = all cores
  bool resume = false;                     // --resume: continue from OUT.checkpoint.h5
  bool fresh = false;                      // --fresh: discard OUT.checkpoint.h5 and start over
  double checkpoint_seconds = 600;         // --checkpoint-every SECONDS (wall clock)
  bool quiet = false;                      // --quiet: no progress lines
};

// The top-level config sections, so that each stage can leave the others'
// keys to them (io::Config::require_all_used).
inline const std::vector<std::string> kStageSections = {"specimen", "pack", "consolidate", "shear", "micro", "fit", "report"};

// The engine's sections (material.*, numerics.*), read by the stages that
// step a System; the analysis stages take the values stored in the states.
inline const std::vector<std::string> kEngineSections = {"material", "numerics"};

// kStageSections without the ones a stage reads itself; for a stage that
// steps nothing (reads_engine false) the engine sections too, so that one
// preset file can configure every stage.
std::vector<std::string> other_sections(const std::vector<std::string>& own, bool reads_engine = true);

// OUT.run.yaml for a finished stage run: the run facts that never go in the
// hashed artifact (threads, seconds, steps of this process, rates).
void write_stage_run_record(const StageOptions& options, int threads, double wall_seconds,
                            std::uint64_t steps_this_run, const protocols::ResumableProtocol& protocol,
                            const dem::System& system);

}  // namespace triax::stage
