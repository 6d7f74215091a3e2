#include "pipeline/config_diff.hpp"

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>

namespace triax::pipeline {
namespace {

std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsNull()) return "~";
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>& leaves) {
  if (node.IsMap() && node.size() > 0) {
    for (const auto& item : node) {
      const std::string key = item.first.Scalar();
      flatten(item.second, prefix.empty() ? key : prefix + "." + key, leaves);
    }
    return;
  }
  leaves[prefix.empty() ? "(the whole configuration)" : prefix] = flow_text(node);
}

std::optional<std::map<std::string, std::string>> leaves_of(const std::string& yaml) {
  try {
    std::map<std::string, std::string> leaves;
    const YAML::Node root = YAML::Load(yaml);
    if (!root.IsNull()) flatten(root, "", leaves);
    return leaves;
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

}  // namespace

std::vector<std::string> config_changes(const std::string& old_yaml, const std::string& new_yaml) {
  const auto before = leaves_of(old_yaml);
  const auto after = leaves_of(new_yaml);
  std::vector<std::string> changes;
  if (!before || !after) return changes;
  std::map<std::string, std::pair<std::string, std::string>> keys;
  for (const auto& [key, value] : *before) keys[key] = {value, "(none)"};
  for (const auto& [key, value] : *after) {
    auto [it, inserted] = keys.try_emplace(key, "(none)", value);
    if (!inserted) it->second.second = value;
  }
  for (const auto& [key, values] : keys)
    if (values.first != values.second) changes.push_back(key + ": " + values.first + " -> " + values.second);
  return changes;
}

}  // namespace triax::pipeline
