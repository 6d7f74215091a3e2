#pragma once
// What every stage program shares around its main: the configuration from
// --config and --set and the thread count. The exit status contract is
// core/run_program.hpp's (the runner keeps it too).
#include <optional>
#include <string>
#include <vector>

#include "io/config.hpp"

namespace triax::stage {

io::Config load_config(const std::optional<std::string>& config_path, const std::vector<std::string>& sets);

// 0 means all cores. Returns the count in use.
int use_threads(int threads);

}  // namespace triax::stage
