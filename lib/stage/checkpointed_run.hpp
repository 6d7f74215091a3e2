#pragma once
// The run-with-checkpoints block of every stage that steps a protocol
// (pack, consolidate, shear): advance it with a progress line on stderr, a
// checkpoint every --checkpoint-every seconds and, on SIGINT or SIGTERM, a
// checkpoint and one message naming it ("rerun with --resume"). The stage
// exits 3 when it stopped.
#include <cstdint>
#include <string>

#include "io/state_file.hpp"
#include "protocols/resumable.hpp"
#include "stage/stage_options.hpp"

namespace triax::stage {

// Steps between looks at the clock and the stop flag: a multiple of every
// protocol's check and record intervals' granularity (200 steps).
inline constexpr std::uint64_t kChunkSteps = 2000;

struct CheckpointedRun {
  bool stopped = false;
  double wall_seconds = 0.0;  // of this process's stepping
  std::uint64_t steps = 0;    // stepped by this process
};

CheckpointedRun run_with_checkpoints(const char* program, protocols::ResumableProtocol& protocol,
                                     const StageOptions& options, const std::string& checkpoint_path,
                                     const io::Provenance& provenance);

}  // namespace triax::stage
