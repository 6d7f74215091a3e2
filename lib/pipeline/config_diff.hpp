#pragma once
// What changed between two configurations, by dotted key, for `triax
// status`: "shear.confining_pressure_kpa: 100 -> 200".
#include <string>
#include <vector>

namespace triax::pipeline {

// One line per key whose value differs (nested maps are flattened to dotted
// keys; lists and scalars compare by their YAML text; "(none)" for a key
// only one side has), in key order. Empty when either text is not YAML or
// nothing differs.
std::vector<std::string> config_changes(const std::string& old_yaml, const std::string& new_yaml);

}  // namespace triax::pipeline
