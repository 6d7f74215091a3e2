#pragma once
// Is a run fresh, and if not, why: the one staleness decision, shared by
// `triax run` (what to execute), `triax status` (what to explain) and
// `triax check` / `triax bless` (which outputs to read). Like
// `ninja -d explain`, every answer carries its reasons.
#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/lock_file.hpp"
#include "pipeline/plan.hpp"
#include "pipeline/program_lookup.hpp"
#include "pipeline/run_key.hpp"
#include "pipeline/store.hpp"

namespace triax::pipeline {

enum class RunState {
  fresh,      // runs/KEY/out.h5 is in the store with the hash recorded for it
  stale,      // the lock file records this run under another key: reasons say what changed
  missing,    // never run, or its output is not in the store
  failed,     // the last attempt at this key failed: `log` is its log
  corrupted,  // runs/KEY/out.h5 is there but its hash is not the recorded one
  waiting,    // an input is not fresh, so this run's key is not known yet
};

struct RunStatus {
  std::string id;
  RunState state = RunState::missing;
  RunKey key;               // key.key empty while waiting
  std::string output_hash;  // fresh: the output's hash
  std::vector<std::string> reasons;  // why not fresh (also for waiting: what is known to have changed)
  std::string log;          // failed: the log of the failed attempt
  // The reasons with every run of a long list named (`status -v`); empty
  // when no list was shortened. `reasons` names kListedRuns of each list.
  std::vector<std::string> reasons_in_full = {};
};

// How many runs of a list (inputs that changed, inputs waited for) a
// reason names before "... and N more": a report reads up to 57 inputs.
inline constexpr std::size_t kListedRuns = 3;

// "a, b, c and 54 more" (every name when `shown` >= their count).
std::string listed(const std::vector<std::string>& names, std::size_t shown);

// The decision for `run` with its current key. Fresh when runs/KEY/out.h5
// hashes to what the lock file records for this run under KEY, or (when
// the lock records it under another key, or not at all) to the store
// entry's output.hash. Hashes the output file.
RunStatus assess_run(const PlannedRun& run, const RunKey& key, const Store& store, const LockFile& lock);

// What differs between the lock file's entry for `run` and its current key
// components: "program triax-shear changed", "config changed
// (shear.confining_pressure_kpa: 100 -> 200)", "input consolidate[f=0.2]
// changed", "57 inputs changed: shear[f=0,p=10], ... and 54 more". Inputs
// are compared only when compare_inputs (a waiting run's input hashes are
// not known), the program's hash only when compare_program (an entry run in
// another store was run by another build); lists name `shown` runs.
std::vector<std::string> changes_since(const LockEntry& entry, const PlannedRun& run, const RunKey& key,
                                       const Store& store, bool compare_inputs, bool compare_program = true,
                                       std::size_t shown = kListedRuns);

// Whether the lock file's entry was run in this store (its key is there):
// only then do its program and input hashes say anything about this store.
bool ran_in(const Store& store, const LockEntry& entry);

// The status of every run in `ids` (plan order, inputs before readers, as
// runs_for_targets gives), each key computed from its inputs' current
// outputs; a run reading a non-fresh input is waiting.
std::vector<RunStatus> survey(const Plan& plan, const std::vector<std::string>& ids, const Store& store,
                              const LockFile& lock, ProgramIdentities& programs);

// "fresh", "stale: config changed (a: 1 -> 2); program triax-shear changed",
// "missing", "failed (log: PATH)", "corrupted: output hash differs from the
// lock file", "waits for consolidate[f=0.2]"; with in_full, long lists
// name every run.
std::string describe(const RunStatus& status, bool in_full = false);

}  // namespace triax::pipeline
