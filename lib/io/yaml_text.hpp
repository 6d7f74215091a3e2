#pragma once
// A YAML value as the user wrote it, for messages: a scalar as is ("" for
// an empty one), null as "null", a missing node as "nothing", lists and
// maps in flow style. The config's and the pipeline file's errors share it.
#include <yaml-cpp/yaml.h>

#include <string>

namespace triax::io {

inline std::string yaml_text(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  if (node.IsNull()) return "null";
  if (node.IsScalar()) return node.Scalar().empty() ? "\"\"" : node.Scalar();
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

}  // namespace triax::io
