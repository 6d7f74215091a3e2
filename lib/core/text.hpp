#pragma once
// Small text helpers every layer's messages use.
#include <string>
#include <vector>

namespace triax::core {

// "a, b, c" (or with another separator); "" for none.
inline std::string joined(const std::vector<std::string>& parts, const std::string& separator = ", ") {
  std::string text;
  for (const std::string& part : parts) {
    if (!text.empty()) text += separator;
    text += part;
  }
  return text;
}

}  // namespace triax::core
