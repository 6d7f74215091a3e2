#pragma once
// A stage run's key: the hash of everything its output can depend on (the
// program's bytes, its configuration, its inputs' output bytes), with the
// components kept so that a changed key can say what changed.
#include <string>
#include <vector>

namespace triax::pipeline {

// One input of a run: the id of the run that made it and the hash of that
// run's output artifact.
struct InputHash {
  std::string id;
  std::string output;
  bool operator==(const InputHash&) const = default;
};

struct RunKey {
  std::string program_hash;  // core::file_hash of the program's executable
  std::string config_hash;   // core::text_hash of the config text given with --config
  std::vector<InputHash> inputs;  // in --in order
  std::string key;           // hex XXH3-64 over all of the above

  bool operator==(const RunKey&) const = default;
};

// Equal components give equal keys; any change to one changes the key.
RunKey make_run_key(const std::string& program_hash, const std::string& config_yaml, std::vector<InputHash> inputs);

}  // namespace triax::pipeline
