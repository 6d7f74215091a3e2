#include "pipeline/substitution.hpp"

namespace triax::pipeline {
namespace {

std::string variable_names(const Variables& variables) {
  if (variables.empty()) return "none are defined";
  std::string names;
  for (const auto& [name, value] : variables) names += (names.empty() ? "" : ", ") + name;
  return "one of: " + names;
}

YAML::Node substitute_scalar(const SourceNode& scalar, const Variables& variables) {
  const std::string& text = scalar.node.Scalar();
  const SourceLocation at = scalar.where();
  // The whole scalar names a variable: its value, list or not, replaces it.
  if (const auto name = variable_reference(text)) return deep_copy(variable(*name, text, at, variables).node);
  std::string out;
  std::size_t done = 0;
  for (auto open = text.find("${"); open != std::string::npos; open = text.find("${", done)) {
    const auto close = text.find('}', open);
    if (close == std::string::npos) fail(at, "'${' without a closing '}' in '" + text + "', expected ${name}");
    const std::string name = text.substr(open + 2, close - open - 2);
    const SourceNode& value = variable(name, text, at, variables);
    if (!value.node.IsScalar()) {
      fail(at, "variable '" + name + "' is a list, which fits only a value that is exactly '${" + name + "}', not '" +
                   text + "'");
    }
    out += text.substr(done, open - done) + value.node.Scalar();
    done = close + 1;
  }
  if (done == 0) return YAML::Node(text);
  return YAML::Node(out + text.substr(done));
}

}  // namespace

std::optional<std::string> variable_reference(const std::string& text) {
  if (text.size() < 4 || text.compare(0, 2, "${") != 0 || text.find('}') != text.size() - 1) return std::nullopt;
  return text.substr(2, text.size() - 3);
}

const SourceNode& variable(const std::string& name, const std::string& text, const SourceLocation& at,
                           const Variables& variables) {
  const auto it = variables.find(name);
  if (it == variables.end()) {
    fail(at, "unknown variable '" + name + "' in '" + text + "', expected " + variable_names(variables));
  }
  return it->second;
}

YAML::Node substitute(const SourceNode& node, const Variables& variables) {
  if (node.node.IsScalar()) return substitute_scalar(node, variables);
  if (node.node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& element : node.node) out.push_back(substitute({element, node.file}, variables));
    return out;
  }
  if (node.node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& entry : map_entries(node, {}, "the configuration")) {
      out[entry.key] = substitute(entry.value, variables);
    }
    return out;
  }
  return YAML::Node(YAML::NodeType::Null);
}

YAML::Node deep_copy(const YAML::Node& node) {
  if (node.IsScalar()) return YAML::Node(node.Scalar());
  if (node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& element : node) out.push_back(deep_copy(element));
    return out;
  }
  if (node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& entry : node) out[entry.first.Scalar()] = deep_copy(entry.second);
    return out;
  }
  return YAML::Node(YAML::NodeType::Null);
}

}  // namespace triax::pipeline
