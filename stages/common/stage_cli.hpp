#pragma once
// The options every stage executable shares (INTERFACES.md), in one place.
// Header-only and included by mains only: CLI11 is slow to compile.
#include <CLI/CLI.hpp>

#include "stage/stage_options.hpp"

namespace triax::stage {

// `input` says what --in is for; empty: the stage takes no input.
// `resumable`: the stage checkpoints (--resume, --checkpoint-every); the
// analysis stages run in seconds and have neither.
inline void add_stage_options(CLI::App& app, StageOptions& o, const std::string& input, bool resumable = true) {
  app.add_option("--config", o.config_path, "YAML configuration; without it the study's defaults apply");
  app.add_option("--set", o.sets, "KEY=VALUE override (dotted key, VALUE read as YAML), repeatable");
  if (!input.empty()) app.add_option("--in", o.inputs, input)->required();
  app.add_option("--out", o.out, "output artifact (HDF5)")->required();
  app.add_option("--threads", o.threads, "OpenMP threads, 0 = all cores")->check(CLI::Range(0, 4096));
  if (resumable) {
    app.add_flag("--resume", o.resume, "continue from OUT.checkpoint.h5 of an interrupted run");
    app.add_flag("--fresh", o.fresh, "discard OUT.checkpoint.h5 of an interrupted run and start over");
    app.add_option("--checkpoint-every", o.checkpoint_seconds, "seconds of wall clock between checkpoints")
        ->check(CLI::Range(0.0, 1e9));
  }
  app.add_flag("--quiet", o.quiet, "no progress lines on stderr");
}

// Parse, then run. CLI11's own failure codes are above 100; the contract
// (INTERFACES.md) is 2 for bad input, 0 for --help.
template <class Run>
int parse_and_run(CLI::App& app, int argc, char** argv, Run&& run) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  return run();
}

}  // namespace triax::stage
