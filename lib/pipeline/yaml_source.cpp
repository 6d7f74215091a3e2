#include "pipeline/yaml_source.hpp"

#include <filesystem>
#include <fstream>
#include <map>

#include "core/input_error.hpp"
#include "io/yaml_text.hpp"

namespace triax::pipeline {

SourceLocation SourceNode::where(const SourceLocation& fallback) const {
  const YAML::Mark mark = node.Mark();
  // An empty value's mark points past it (to the next line), not at it.
  if (!node.IsDefined() || node.IsNull() || mark.is_null()) {
    return fallback.line != 0 ? fallback : SourceLocation{file, 0, 0};
  }
  return {file, mark.line + 1, mark.column + 1};
}

void fail(const SourceLocation& where, const std::string& message) { throw InputError(where.str() + ": " + message); }

YAML::Node load_yaml_file(const std::string& path, const SourceLocation& cited_at) {
  // A directory opens fine and fails only on reading.
  std::error_code ignored;
  std::ifstream stream(path);
  if (!stream || std::filesystem::is_directory(path, ignored)) {
    fail(cited_at, "cannot read '" + path + "', expected a readable YAML file");
  }
  try {
    return YAML::Load(stream);
  } catch (const YAML::ParserException& error) {
    fail({path, error.mark.line + 1, error.mark.column + 1}, "YAML syntax error: " + error.msg);
  }
}

std::vector<MapEntry> map_entries(const SourceNode& map, const SourceLocation& fallback, const std::string& what) {
  if (!map.node.IsDefined() || map.node.IsNull()) return {};
  if (!map.node.IsMap()) fail(map.where(fallback), what + " must be a mapping, not " + io::yaml_text(map.node));
  std::vector<MapEntry> entries;
  // yaml-cpp keeps both entries of a repeated key; the second would be
  // silently shadowed by lookups, so it is refused here.
  std::map<std::string, SourceLocation> seen;
  for (const auto& pair : map.node) {
    const SourceNode key{pair.first, map.file};
    const SourceLocation key_at = key.where(map.where(fallback));
    if (!pair.first.IsScalar()) fail(key_at, "a key of " + what + " must be a name, not " + io::yaml_text(pair.first));
    const std::string text = pair.first.Scalar();
    const auto [first, inserted] = seen.emplace(text, key_at);
    if (!inserted) {
      fail(key_at, "duplicate key '" + text + "' in " + what + " (first at line " + std::to_string(first->second.line) +
                       "), expected each key once");
    }
    entries.push_back({text, key_at, {pair.second, map.file}});
  }
  return entries;
}

void require_known_keys(const std::vector<MapEntry>& entries, const std::vector<std::string>& allowed) {
  for (const auto& entry : entries) {
    bool known = false;
    for (const auto& name : allowed) known = known || name == entry.key;
    if (known) continue;
    std::string list;
    for (const auto& name : allowed) list += (list.empty() ? "" : ", ") + name;
    fail(entry.key_at, "unknown key '" + entry.key + "' (expected one of: " + list + ")");
  }
}

std::string scalar_text(const SourceNode& node, const SourceLocation& fallback, const std::string& what,
                        const std::string& expected) {
  if (!node.node.IsScalar()) fail(node.where(fallback), what + " must be " + expected + ", not " + io::yaml_text(node.node));
  return node.node.Scalar();
}

}  // namespace triax::pipeline
