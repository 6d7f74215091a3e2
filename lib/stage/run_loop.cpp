#include "stage/run_loop.hpp"

#include <chrono>
#include <stdexcept>

#include "stage/checkpoint_file.hpp"
#include "stage/stop_signal.hpp"

namespace triax::stage {

RunOutcome run_resumable(protocols::ResumableProtocol& protocol, const RunLoopOptions& options,
                         ProgressLine& progress) {
  if (options.chunk_steps == 0) throw std::invalid_argument("run_resumable: chunk_steps must be at least 1");
  if (options.checkpoint_path.empty()) throw std::invalid_argument("run_resumable: no checkpoint path");
  using clock = std::chrono::steady_clock;
  const auto save = [&] { write_checkpoint(options.checkpoint_path, options.provenance, protocol.checkpoint()); };
  auto last_checkpoint = clock::now();

  while (!protocol.done()) {
    protocol.advance(options.chunk_steps);
    progress.update(protocol.fraction_done(), protocol.steps_taken(), protocol.particle_count(),
                    protocol.progress_text());
    // A protocol that has just completed needs no checkpoint: its result is
    // written next, even if a signal arrived meanwhile.
    if (protocol.done()) break;
    const auto now = clock::now();
    const bool stop = stop_requested();
    const bool due = options.checkpoint_interval_seconds >= 0 &&
                     std::chrono::duration<double>(now - last_checkpoint).count() >=
                         options.checkpoint_interval_seconds;
    if (stop || due) {
      save();
      last_checkpoint = now;
    }
    if (stop) return RunOutcome::stopped;
  }

  progress.finish(protocol.steps_taken(), protocol.particle_count(), protocol.progress_text());
  return RunOutcome::finished;
}

}  // namespace triax::stage
