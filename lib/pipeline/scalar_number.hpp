#pragma once
// Numbers in a pipeline file are compared by value, not by spelling: an
// input's `where: {p: 100}` matches a run whose foreach wrote 100.0.
#include <optional>
#include <string>

namespace triax::pipeline {

// The value of a decimal number written as YAML does ("100", "-0.2",
// "+1.5e3", ".5"); nullopt for anything else, including .inf, .nan, hex,
// and text with spaces or other trailing characters.
std::optional<double> decimal_number(const std::string& text);

// Whether two scalars' texts mean the same: equal text, or both decimal
// numbers with the same double value ("100" == "100.0" == "1e2").
bool same_scalar(const std::string& a, const std::string& b);

}  // namespace triax::pipeline
