#include "stage/checkpointed_run.hpp"

#include <chrono>
#include <cstdio>

#include "stage/progress.hpp"
#include "stage/run_loop.hpp"

namespace triax::stage {

CheckpointedRun run_with_checkpoints(const char* program, protocols::ResumableProtocol& protocol,
                                     const StageOptions& options, const std::string& checkpoint_path,
                                     const io::Provenance& provenance) {
  ProgressLine progress(program, 5.0, !options.quiet);
  RunLoopOptions loop;
  loop.checkpoint_path = checkpoint_path;
  loop.checkpoint_interval_seconds = options.checkpoint_seconds;
  loop.chunk_steps = kChunkSteps;
  loop.provenance = provenance;
  const std::uint64_t steps_before = protocol.steps_taken();
  const auto started = std::chrono::steady_clock::now();
  CheckpointedRun out;
  out.stopped = run_resumable(protocol, loop, progress) == RunOutcome::stopped;
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  out.steps = protocol.steps_taken() - steps_before;
  if (out.stopped)
    std::fprintf(stderr, "%s: stopped at step %llu (%s); the checkpoint is %s: rerun with --resume to continue\n",
                 program, static_cast<unsigned long long>(protocol.steps_taken()), protocol.progress_text().c_str(),
                 checkpoint_path.c_str());
  return out;
}

}  // namespace triax::stage
