#pragma once
// What every stage does around its protocol: fingerprint its inputs, fill
// the provenance of its artifact, refuse to resume from a checkpoint made
// for another run, and record the run facts that must stay out of the
// hashed artifact (INTERFACES.md, Provenance).
// The files beside the artifact are io/artifact_paths.hpp's.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/artifact_file.hpp"
#include "io/artifact_paths.hpp"
#include "io/config.hpp"

namespace triax::stage {

// MemAvailable of /proc/meminfo, bytes; none where it cannot be read.
std::optional<double> available_memory_bytes();

// program_version is the build's `git describe` (fixed at configure time,
// so reruns of one build hash equal); parameters the resolved YAML of the
// keys read so far (read them all first); one core::file_hash per input.
io::Provenance make_provenance(const std::string& program, const io::Config& config,
                           const std::vector<std::string>& input_paths);

// The facts of one run (of this process: a resumed run counts only the
// steps and seconds since it resumed).
struct RunFacts {
  int threads = 0;
  double wall_seconds = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t particles = 0;
  bool resumed = false;
  double timestep = 0.0;       // s
  double density_scale = 1.0;  // 1
};

// Writes run_record_path_for(out_path) as YAML (host, threads,
// wall_seconds, steps, particles, steps_per_second,
// particle_steps_per_second, resumed, timestep, density_scale), through a
// temporary name and a rename. Never hashed: it differs on every run.
void write_run_record(const std::string& out_path, const RunFacts& facts);

// Refuse (InputError) an --out whose directory does not exist, is not
// writable (a probe file is created and removed beside it), or that is a
// directory, or that is one of the `inputs` (the same file by identity, not
// by spelling: the input would be overwritten). Call before the first step:
// fail before hours of stepping, not after. `what` says what the file holds.
void check_output_path(const std::string& out, const std::string& what,
                       const std::vector<std::string>& inputs = {});

// Remove a finished run's checkpoint (absent is fine); call after commit().
void remove_checkpoint(const std::string& checkpoint_path);

// InputError unless the checkpoint was made by the same program with the
// same parameters and inputs as `now` (the program version may differ: a
// rebuild may resume). Also InputError if it is missing or unreadable.
void check_resume(const std::string& checkpoint_path, const io::Provenance& now);

// A fresh run (no --resume) never silently discards an interrupted run's
// checkpoint: InputError naming --resume and --fresh when one is there,
// unless `fresh` (--fresh), which removes it. --resume with --fresh is
// refused too.
void refuse_forgotten_checkpoint(const std::string& checkpoint_path, bool resume, bool fresh);

}  // namespace triax::stage
