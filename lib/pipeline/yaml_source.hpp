#pragma once
// YAML read with its whereabouts: every node of a pipeline file (or of a
// config file it names) is handled together with the file it came from, so
// that each message can start "file:line:column: ".
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "pipeline/plan.hpp"

namespace triax::pipeline {

// A node and the file it was read from.
struct SourceNode {
  YAML::Node node;
  std::string file;

  SourceNode() = default;
  SourceNode(YAML::Node node_, std::string file_) : node(std::move(node_)), file(std::move(file_)) {}
  SourceNode(const SourceNode&) = default;
  // yaml-cpp's Node::operator= writes through to the node assigned to (a
  // Node is a reference into its document), which would change the file
  // that was read; assigning a SourceNode rebinds it instead.
  SourceNode& operator=(const SourceNode& other) {
    node.reset(other.node);
    file = other.file;
    return *this;
  }

  // The node's position; a null value written as nothing (`key:`) has no
  // position of its own, so the caller passes where its key is.
  SourceLocation where(const SourceLocation& fallback = {}) const;
};

// Throws triax::InputError("<where>: <message>").
[[noreturn]] void fail(const SourceLocation& where, const std::string& message);

// Parses a YAML file. A file that cannot be read is an error at `cited_at`
// (where the pipeline file names it) naming the path; a syntax error is an
// error at its own line and column in that file.
YAML::Node load_yaml_file(const std::string& path, const SourceLocation& cited_at);


// One entry of a mapping: its key's text and position, and its value.
struct MapEntry {
  std::string key;
  SourceLocation key_at;
  SourceNode value;
  SourceLocation value_at() const { return value.where(key_at); }
};

// The entries of a mapping in file order. Refuses a node that is not a
// mapping ("<what> must be a mapping of ..."), a key that is not a scalar,
// and a key written twice. A null node (nothing written) has no entries.
std::vector<MapEntry> map_entries(const SourceNode& map, const SourceLocation& fallback, const std::string& what);

// Refuses an entry whose key is not one of `allowed`, listing them.
void require_known_keys(const std::vector<MapEntry>& entries, const std::vector<std::string>& allowed);

// A scalar's text; refuses anything else ("<what> must be <expected>").
std::string scalar_text(const SourceNode& node, const SourceLocation& fallback, const std::string& what,
                        const std::string& expected);

}  // namespace triax::pipeline
