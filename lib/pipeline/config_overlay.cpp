#include "pipeline/config_overlay.hpp"

#include <optional>

#include "pipeline/substitution.hpp"

namespace triax::pipeline {
namespace {

// The value of `key` in a mapping, without yaml-cpp's operator[] (which
// compares keys after conversion and may add entries to non-const nodes).
std::optional<YAML::Node> find_key(const YAML::Node& map, const std::string& key) {
  for (const auto& entry : map) {
    if (entry.first.Scalar() == key) return entry.second;
  }
  return std::nullopt;
}

}  // namespace

YAML::Node merged(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return deep_copy(over);
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& entry : base) {
    const std::string key = entry.first.Scalar();
    const auto replacement = find_key(over, key);
    out[key] = replacement ? merged(entry.second, *replacement) : deep_copy(entry.second);
  }
  for (const auto& entry : over) {
    const std::string key = entry.first.Scalar();
    if (!find_key(base, key)) out[key] = deep_copy(entry.second);
  }
  return out;
}

YAML::Node with_value_at(const YAML::Node& config, const std::vector<std::string>& path, const YAML::Node& value) {
  if (path.empty()) return deep_copy(value);
  YAML::Node out(YAML::NodeType::Map);
  bool replaced = false;
  if (config.IsMap()) {
    for (const auto& entry : config) {
      const std::string key = entry.first.Scalar();
      if (key != path.front()) {
        out[key] = deep_copy(entry.second);
        continue;
      }
      out[key] = with_value_at(entry.second, {path.begin() + 1, path.end()}, value);
      replaced = true;
    }
  }
  if (!replaced) out[path.front()] = with_value_at(YAML::Node(), {path.begin() + 1, path.end()}, value);
  return out;
}

}  // namespace triax::pipeline
