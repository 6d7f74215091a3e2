#include "pipeline/scalar_number.hpp"

#include <cctype>
#include <charconv>

namespace triax::pipeline {

std::optional<double> decimal_number(const std::string& text) {
  // from_chars takes '-' but not '+', and also "inf"/"nan", which YAML
  // spells .inf/.nan: a digit or '.' must follow the sign.
  const std::size_t start = !text.empty() && text[0] == '+' ? 1 : 0;
  const std::size_t body = start == 0 && !text.empty() && text[0] == '-' ? 1 : start;
  if (body >= text.size()) return std::nullopt;
  const char lead = text[body];
  if (!std::isdigit(static_cast<unsigned char>(lead)) && lead != '.') return std::nullopt;
  double value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data() + start, end, value);
  if (result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

bool same_scalar(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto x = decimal_number(a);
  const auto y = decimal_number(b);
  return x && y && *x == *y;
}

}  // namespace triax::pipeline
