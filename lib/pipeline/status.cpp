#include "pipeline/status.hpp"

#include <cstdint>
#include <map>
#include <optional>

#include "core/text.hpp"
#include "io/data_hash.hpp"
#include "pipeline/config_diff.hpp"

namespace triax::pipeline {
namespace {


std::vector<std::string> ids_of(const std::vector<InputHash>& inputs) {
  std::vector<std::string> ids;
  for (const InputHash& input : inputs) ids.push_back(input.id);
  return ids;
}

}  // namespace

std::string listed(const std::vector<std::string>& names, std::size_t shown) {
  if (names.size() <= shown) return core::joined(names, ", ");
  const std::vector<std::string> first(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(shown));
  return core::joined(first, ", ") + " and " + std::to_string(names.size() - shown) + " more";
}

bool ran_in(const Store& store, const LockEntry& entry) {
  return store.has_output(entry.key) || store.recorded_config(entry.key).has_value();
}

std::vector<std::string> changes_since(const LockEntry& entry, const PlannedRun& run, const RunKey& key,
                                       const Store& store, bool compare_inputs, bool compare_program,
                                       std::size_t shown) {
  std::vector<std::string> changes;
  if (entry.program != run.program)
    changes.push_back("program changed (" + entry.program + " -> " + run.program + ")");
  else if (compare_program && entry.program_hash != key.program_hash)
    changes.push_back("program " + run.program + " changed");
  if (entry.config_hash != key.config_hash) {
    const std::optional<std::string> before = store.recorded_config(entry.key);
    const std::vector<std::string> keys = before ? config_changes(*before, run.config_yaml) : std::vector<std::string>{};
    changes.push_back(keys.empty() ? "config changed" : "config changed (" + core::joined(keys, ", ") + ")");
  }
  if (ids_of(entry.inputs) != run.inputs) {
    changes.push_back("inputs changed ([" + listed(ids_of(entry.inputs), shown) + "] -> [" + listed(run.inputs, shown) +
                      "])");
  } else if (compare_inputs) {
    std::vector<std::string> changed;
    for (std::size_t k = 0; k < entry.inputs.size() && k < key.inputs.size(); ++k)
      if (entry.inputs[k].output != key.inputs[k].output) changed.push_back(entry.inputs[k].id);
    if (changed.size() == 1) changes.push_back("input " + changed.front() + " changed");
    if (changed.size() > 1) changes.push_back(std::to_string(changed.size()) + " inputs changed: " + listed(changed, shown));
  }
  return changes;
}

RunStatus assess_run(const PlannedRun& run, const RunKey& key, const Store& store, const LockFile& lock) {
  RunStatus status{run.id, RunState::missing, key, "", {}, ""};
  const auto locked = lock.runs.find(run.id);
  const LockEntry* entry = locked != lock.runs.end() ? &locked->second : nullptr;
  const bool locked_under_key = entry != nullptr && entry->key == key.key;

  if (store.has_output(key.key)) {
    const std::optional<std::string> expected =
        locked_under_key ? std::optional<std::string>(entry->output) : store.recorded_output_hash(key.key);
    const std::string actual = io::data_hash(store.output_path(key.key));
    if (expected && *expected == actual) {
      status.state = RunState::fresh;
      status.output_hash = actual;
      return status;
    }
    status.state = RunState::corrupted;
    status.reasons.push_back(!expected          ? "the store entry has no output.hash"
                             : locked_under_key ? "output hash differs from the lock file"
                                                : "output hash differs from the store's record");
    return status;
  }
  if (const std::optional<std::string> log = store.failure_log(key.key)) {
    status.state = RunState::failed;
    status.log = *log;
    return status;
  }
  if (entry == nullptr) return status;  // never run
  if (locked_under_key) {
    status.reasons.push_back("not in the store " + store.root());
    return status;
  }
  if (!ran_in(store, *entry)) {
    // The lock file's entry was run in another store (a fresh clone's, another
    // machine's): this store has no run to compare a program or an input's
    // output with. The run is new here; say what else differs from the
    // recorded one (its configuration, its inputs' ids).
    status.reasons.push_back("new in this store");
    for (std::string& change : changes_since(*entry, run, key, store, /*compare_inputs=*/false,
                                             /*compare_program=*/false))
      status.reasons.push_back(std::move(change));
    return status;
  }
  status.state = RunState::stale;
  status.reasons = changes_since(*entry, run, key, store, /*compare_inputs=*/true);
  if (status.reasons.empty()) status.reasons.push_back("run key changed (" + entry->key + " -> " + key.key + ")");
  std::vector<std::string> in_full =
      changes_since(*entry, run, key, store, /*compare_inputs=*/true, /*compare_program=*/true, SIZE_MAX);
  if (!in_full.empty() && in_full != status.reasons) status.reasons_in_full = std::move(in_full);
  return status;
}

std::vector<RunStatus> survey(const Plan& plan, const std::vector<std::string>& ids, const Store& store,
                              const LockFile& lock, ProgramIdentities& programs) {
  std::map<std::string, const PlannedRun*> by_id;
  for (const PlannedRun& run : plan.runs) by_id[run.id] = &run;
  std::map<std::string, std::string> fresh_outputs;
  std::vector<RunStatus> statuses;
  for (const std::string& id : ids) {
    const PlannedRun& run = *by_id.at(id);
    std::vector<InputHash> inputs;
    std::vector<std::string> not_fresh;
    for (const std::string& input : run.inputs) {
      const auto output = fresh_outputs.find(input);
      if (output == fresh_outputs.end())
        not_fresh.push_back(input);
      else
        inputs.push_back({input, output->second});
    }
    const ProgramIdentity& program = programs.of(run.program);
    if (not_fresh.empty()) {
      statuses.push_back(assess_run(run, make_run_key(program.hash, run.config_yaml, inputs), store, lock));
      if (statuses.back().state == RunState::fresh) fresh_outputs[id] = statuses.back().output_hash;
      continue;
    }
    RunStatus waiting{id, RunState::waiting, {}, "", {"waits for " + listed(not_fresh, kListedRuns)}, ""};
    std::vector<std::string> in_full = {"waits for " + listed(not_fresh, SIZE_MAX)};
    const auto locked = lock.runs.find(id);
    if (locked != lock.runs.end()) {
      const RunKey partial = make_run_key(program.hash, run.config_yaml, {});
      const bool ran_here = ran_in(store, locked->second);
      for (std::string& change : changes_since(locked->second, run, partial, store, /*compare_inputs=*/false, ran_here))
        waiting.reasons.push_back(std::move(change));
      for (std::string& change :
           changes_since(locked->second, run, partial, store, /*compare_inputs=*/false, ran_here, SIZE_MAX))
        in_full.push_back(std::move(change));
    }
    if (in_full != waiting.reasons) waiting.reasons_in_full = std::move(in_full);
    statuses.push_back(std::move(waiting));
  }
  return statuses;
}

std::string describe(const RunStatus& status, bool in_full) {
  const std::string reasons =
      core::joined(in_full && !status.reasons_in_full.empty() ? status.reasons_in_full : status.reasons, "; ");
  switch (status.state) {
    case RunState::fresh: return "fresh";
    case RunState::stale: return "stale: " + reasons;
    case RunState::missing: return reasons.empty() ? "missing" : "missing: " + reasons;
    case RunState::failed: return "failed (log: " + status.log + ")";
    case RunState::corrupted: return "corrupted: " + reasons;
    case RunState::waiting: return reasons;
  }
  return reasons;
}

}  // namespace triax::pipeline
