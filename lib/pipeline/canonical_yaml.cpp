#include "pipeline/canonical_yaml.hpp"

#include <map>
#include <stdexcept>

namespace triax::pipeline {
namespace {

// YAML::Emitter does the quoting: it writes a string plain exactly when a
// parser reads the plain form back as that string (and never for null
// look-alikes), double-quoted otherwise.
void emit(YAML::Emitter& out, const YAML::Node& node) {
  if (node.IsScalar()) {
    out << node.Scalar();
  } else if (node.IsSequence()) {
    out << YAML::Flow << YAML::BeginSeq;
    for (const auto& element : node) emit(out, element);
    out << YAML::EndSeq;
  } else if (node.IsMap()) {
    std::map<std::string, YAML::Node> sorted;
    for (const auto& entry : node) sorted.emplace(entry.first.Scalar(), entry.second);
    if (sorted.empty()) out << YAML::Flow;
    out << YAML::BeginMap;
    for (const auto& [key, value] : sorted) {
      out << YAML::Key << key << YAML::Value;
      emit(out, value);
    }
    out << YAML::EndMap;
  } else {
    out << YAML::Null;
  }
}

}  // namespace

std::string canonical_yaml(const YAML::Node& config) {
  if (!config.IsDefined() || config.IsNull()) return "{}\n";
  YAML::Emitter out;
  out.SetMapFormat(YAML::Block);
  emit(out, config);
  if (!out.good()) throw std::logic_error("canonical_yaml: " + out.GetLastError());
  return std::string(out.c_str()) + "\n";
}

}  // namespace triax::pipeline
