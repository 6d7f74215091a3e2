#pragma once
// ${name} in a pipeline file's values: the file's `vars`, and inside a
// stage with foreach the run's own matrix values (which shadow vars).
#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>

#include "pipeline/yaml_source.hpp"

namespace triax::pipeline {

// Name -> value as written in the file: a scalar, or a sequence of scalars
// or of mappings of names to scalars (zipped foreach values).
using Variables = std::map<std::string, SourceNode>;

// The name in a scalar that is exactly "${name}"; nullopt otherwise.
std::optional<std::string> variable_reference(const std::string& text);

// The variable `name`, which `text` (at `at`) refers to; an InputError
// listing the known variables if there is none.
const SourceNode& variable(const std::string& name, const std::string& text, const SourceLocation& at,
                           const Variables& variables);

// A fresh copy of `node` (sharing nothing with it) in which a scalar that
// is exactly "${name}" becomes a copy of that variable's value, scalar or
// sequence, and "${name}" inside a longer scalar becomes the variable's
// text (a sequence cannot go there). An unknown variable or an unclosed
// "${" is an InputError at the scalar. Keys are not substituted.
YAML::Node substitute(const SourceNode& node, const Variables& variables);

// A fresh copy of `node`: yaml-cpp nodes are references, and a plan's
// configs are merged and set without touching what they came from.
YAML::Node deep_copy(const YAML::Node& node);

}  // namespace triax::pipeline
