#pragma once
// The loop every long-running stage shares: advance the protocol in chunks,
// show progress, write a checkpoint every so many wall-clock seconds, and on
// SIGINT/SIGTERM write one and stop cleanly. A killed run loses at most one
// interval; a resumed one ends in the same bytes as an uninterrupted one,
// because the protocol's own state, not the clock, decides every step.
#include <cstdint>
#include <string>

#include "io/artifact_file.hpp"
#include "protocols/resumable.hpp"
#include "stage/progress.hpp"

namespace triax::stage {

struct RunLoopOptions {
  std::string checkpoint_path;               // e.g. OUT.checkpoint.h5
  // Wall clock between checkpoints; 0: after every chunk; < 0: never (but
  // still on a signal).
  double checkpoint_interval_seconds = 600;
  std::uint64_t chunk_steps = 2000;          // steps between looks at the clock and the stop flag
  io::Provenance provenance;                  // stored in the checkpoint
};

enum class RunOutcome { finished, stopped };

// On `stopped` the checkpoint holds the state to resume from. On `finished`
// any checkpoint is left in place: the stage removes it (remove_checkpoint)
// only after its result is committed, so a crash while writing the result
// loses nothing.
RunOutcome run_resumable(protocols::ResumableProtocol& protocol, const RunLoopOptions& options,
                         ProgressLine& progress);

}  // namespace triax::stage
