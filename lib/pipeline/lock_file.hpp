#pragma once
// The lock file beside a pipeline file (pipeline/smoke.yaml ->
// pipeline/smoke.lock), like dvc.lock: for every run that finished, the key
// it ran under, what the key was made of, and the hash of its output.
// Meant to be committed; deterministic (runs sorted by id), rewritten
// atomically after every finished run so that a killed runner keeps every
// run that finished.
//
//   runs:
//     shear[f=0.2,p=100]:
//       key: 3f...
//       program: triax-shear
//       program_hash: 91...
//       config_hash: 0c...
//       inputs:
//         - id: consolidate[f=0.2]
//           output: 5e...
//       output: a7...
#include <map>
#include <string>
#include <vector>

#include "pipeline/plan.hpp"
#include "pipeline/run_key.hpp"

namespace triax::pipeline {

struct LockEntry {
  std::string key;
  std::string program;
  std::string program_hash;
  std::string config_hash;
  std::vector<InputHash> inputs;
  std::string output;  // core::file_hash of out.h5

  bool operator==(const LockEntry&) const = default;
};

struct LockFile {
  std::map<std::string, LockEntry> runs;  // by run id
  bool operator==(const LockFile&) const = default;
};

// <plan.directory>/<plan.name>.lock
std::string lock_path_for(const Plan& plan);

// An absent file is an empty lock. InputError "path:line:col: ..." for a
// malformed one.
LockFile read_lock_file(const std::string& path);
std::string lock_file_text(const LockFile& lock);
void write_lock_file(const std::string& path, const LockFile& lock);

// PATH.flock: the side file whose exclusive flock serializes
// record_lock_entry's read-merge-write of the lock file at PATH.
std::string lock_file_flock_path(const std::string& path);

// Sets one run's entry in the lock file at `path`, keeping every other
// entry: reads the file, merges, and rewrites it atomically while holding
// an exclusive flock of lock_file_flock_path(path) (waiting for it), so
// that processes recording different runs at once (SLURM jobs, job.hpp)
// never lose each other's entries. Does not rewrite an unchanged file.
void record_lock_entry(const std::string& path, const std::string& run_id, const LockEntry& entry);

}  // namespace triax::pipeline
