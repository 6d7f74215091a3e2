#pragma once
// The one text of a run's configuration that is hashed and handed to the
// program with --config. Equal configurations give byte-equal text:
// - mappings in block style, keys in byte order (std::map), an empty one
//   as `{}`; sequences, and everything inside them, in flow style `[a, b]`;
// - a scalar is its text as read (so 0.20 stays 0.20 and 1e3 stays 1e3):
//   plain where yaml-cpp reads that plain text back as the same text, not
//   as null; double-quoted (with escapes) otherwise, e.g. "", "~", "a: b",
//   "#x", " lead". The file's own quoting is not kept: "100" and 100 give
//   the same text, as they give the same value to io::Config, which reads
//   every scalar by its text;
// - null as `~`; the text ends with a newline.
// yaml-cpp parses the text back to the same tree, and io::Config reads it.
#include <yaml-cpp/yaml.h>

#include <string>

namespace triax::pipeline {

// A null or absent root is the empty configuration, "{}\n". Keys must be
// scalars (the pipeline file's reader refuses others).
std::string canonical_yaml(const YAML::Node& config);

}  // namespace triax::pipeline
