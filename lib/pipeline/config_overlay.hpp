#pragma once
// How a run's configuration is layered: the pipeline's base config, the
// stage's config over it, then the stage's `set:` overrides. Both return
// fresh trees and leave their arguments alone.
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace triax::pipeline {

// `over` merged onto `base`: where both are mappings they merge key by key,
// recursively (keys of base first, in their order, then the new ones);
// anything else in `over` (a value, a list, null) replaces what base had.
YAML::Node merged(const YAML::Node& base, const YAML::Node& over);

// `config` with `value` at the path {"shear", "confining_pressure_kpa"},
// like a program's --set: it replaces whatever was at that key, and a
// value found where the path needs a section gives way to a new section.
YAML::Node with_value_at(const YAML::Node& config, const std::vector<std::string>& path, const YAML::Node& value);

}  // namespace triax::pipeline
