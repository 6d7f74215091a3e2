#include "io/config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "io/yaml_text.hpp"

namespace triax::io {
namespace {

constexpr const char* kSetOrigin = "--set";
constexpr const char* kDefaultsSource = "(defaults)";

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

// "a.b.c" -> {"a", "a.b"}: the sections that must not themselves be values.
std::vector<std::string> proper_prefixes(const std::string& key) {
  std::vector<std::string> prefixes;
  for (auto dot = key.find('.'); dot != std::string::npos; dot = key.find('.', dot + 1)) {
    prefixes.push_back(key.substr(0, dot));
  }
  return prefixes;
}

bool has_empty_component(const std::string& key) {
  return key.empty() || key.front() == '.' || key.back() == '.' ||
         key.find("..") != std::string::npos;
}


// Shortest text that reads back to the same double; for range descriptions.
std::string shortest(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// The canonical text of a double in resolved_yaml(): "%.17g" round-trips,
// and YAML spells infinity ".inf".
std::string render_double(double value) {
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string render_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", byte);
      out += escape;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string render_key(const std::string& component) {
  const bool plain = std::all_of(component.begin(), component.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
  return plain ? component : render_string(component);
}

enum class NumberParse { ok, not_a_number, out_of_range };

// YAML float syntax (including .inf and .nan), nothing trailing.
NumberParse parse_double(const std::string& text, double& value) {
  std::string body = text;
  double sign = 1;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    sign = body.front() == '-' ? -1 : 1;
    body.erase(0, 1);
  }
  if (body == ".inf" || body == ".Inf" || body == ".INF") {
    value = sign * std::numeric_limits<double>::infinity();
    return NumberParse::ok;
  }
  if (body == ".nan" || body == ".NaN" || body == ".NAN") {
    value = std::numeric_limits<double>::quiet_NaN();
    return NumberParse::ok;
  }
  // from_chars takes no sign of its own here, so "+-1" stays refused.
  if (body.empty() || body.front() == '+' || body.front() == '-') return NumberParse::not_a_number;
  const auto result = std::from_chars(body.data(), body.data() + body.size(), value);
  if (result.ptr != body.data() + body.size()) return NumberParse::not_a_number;
  if (result.ec == std::errc::result_out_of_range) return NumberParse::out_of_range;
  if (result.ec != std::errc()) return NumberParse::not_a_number;
  value *= sign;
  return NumberParse::ok;
}

// Decimal integer syntax only: "1.5", "2.0" and "1e3" are not integers.
NumberParse parse_int(const std::string& text, std::int64_t& value) {
  // from_chars takes a '-' but not a '+'; YAML allows both.
  const std::size_t skip = text.size() > 1 && text[0] == '+' && text[1] != '-' ? 1 : 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data() + skip, end, value);
  if (text.empty() || result.ptr != end) return NumberParse::not_a_number;
  if (result.ec == std::errc::result_out_of_range) return NumberParse::out_of_range;
  return result.ec == std::errc() ? NumberParse::ok : NumberParse::not_a_number;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

[[noreturn]] void refuse(const std::string& origin, const std::string& message) {
  throw InputError(origin + ": " + message);
}

// "<key> = <value> <complaint>", the shape of every value error.
[[noreturn]] void refuse_value(const std::string& origin, const std::string& key,
                               const std::string& value, const std::string& complaint) {
  refuse(origin, key + " = " + value + " " + complaint);
}

double checked_double(const std::string& origin, const std::string& key, const YAML::Node& node,
                      const Range& range) {
  double value = 0;
  const auto parsed = node.IsScalar() ? parse_double(node.Scalar(), value) : NumberParse::not_a_number;
  if (parsed == NumberParse::not_a_number) refuse_value(origin, key, yaml_text(node), "is not a number");
  if (parsed == NumberParse::out_of_range || !range.contains(value)) {
    refuse_value(origin, key, yaml_text(node), "is outside the allowed range " + range.describe());
  }
  return value;
}

// Sorted nesting of dotted keys, for resolved_yaml().
struct Section {
  std::map<std::string, Section> children;
  std::string value;  // empty for a section
};

void emit(const Section& section, int indent, std::string& out) {
  for (const auto& [name, child] : section.children) {
    out.append(static_cast<std::size_t>(indent), ' ');
    out += render_key(name) + ":";
    if (child.children.empty()) {
      out += " " + child.value + "\n";
    } else {
      out += "\n";
      emit(child, indent + 2, out);
    }
  }
}

}  // namespace

bool Range::contains(double value) const {
  // Written so that NaN fails every comparison and is refused.
  const bool above_min = min_inclusive ? value >= min : value > min;
  const bool below_max = max_inclusive ? value <= max : value < max;
  return above_min && below_max;
}

std::string Range::describe() const {
  // Appended piece by piece: GCC 12 -O3 warns falsely (-Wrestrict) on "[" + std::string.
  std::string text(min_inclusive ? "[" : "(");
  text += shortest(min);
  text += ", ";
  text += shortest(max);
  text += max_inclusive ? "]" : ")";
  return text;
}

Config::Config() : source_(kDefaultsSource) {}

Config Config::from_file(const std::string& path) {
  // A directory opens fine and fails only on reading, with no InputError.
  std::error_code ignored;
  std::ifstream file(path);
  if (!file || std::filesystem::is_directory(path, ignored)) {
    throw InputError(path + ": cannot open the configuration file");
  }
  YAML::Node root;
  try {
    root = YAML::Load(file);
  } catch (const YAML::ParserException& error) {
    refuse(path + ":" + std::to_string(error.mark.line + 1) + ":" + std::to_string(error.mark.column + 1),
           "YAML syntax error: " + error.msg);
  }
  Config config;
  config.source_ = path;
  if (root.IsNull()) return config;  // an empty file: all defaults
  if (!root.IsMap()) refuse(path, "the configuration must be a YAML mapping of keys, not " + yaml_text(root));
  config.insert_tree("", root, path, "");
  return config;
}

void Config::set(const std::string& key_equals_value) {
  const auto equals = key_equals_value.find('=');
  if (equals == std::string::npos) refuse(kSetOrigin, "'" + key_equals_value + "' is not KEY=VALUE");
  const std::string key = trim(key_equals_value.substr(0, equals));
  const std::string text = key_equals_value.substr(equals + 1);
  if (has_empty_component(key)) refuse(kSetOrigin, "'" + key_equals_value + "' has an empty key");
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    refuse_value(kSetOrigin, key, text, "is not valid YAML (" + error.msg + ")");
  }
  // The new value replaces the key, everything below it, and any value
  // given where its path now needs a section.
  given_.erase(key);
  for (auto it = given_.lower_bound(key + "."); it != given_.end() && starts_with(it->first, key + ".");) {
    it = given_.erase(it);
  }
  for (const auto& prefix : proper_prefixes(key)) given_.erase(prefix);
  insert_tree(key, value, kSetOrigin, "");
}

void Config::insert_tree(const std::string& key, const YAML::Node& node, const std::string& origin,
                         const std::string& line) {
  if (!node.IsMap()) {
    insert_leaf(key, node, origin, line);
    return;
  }
  // An empty map adds nothing: it is a section with every default.
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) refuse(origin, "key " + yaml_text(entry.first) + " under '" + key + "' is not a name");
    const std::string name = entry.first.Scalar();
    const std::string child = key.empty() ? name : key + "." + name;
    if (has_empty_component(name)) refuse(origin, "'" + child + "' has an empty key");
    // The key's line in the file helps find the second of two clashing keys.
    const std::string key_line =
        origin == kSetOrigin ? "" : " (line " + std::to_string(entry.first.Mark().line + 1) + ")";
    insert_tree(child, entry.second, origin, key_line);
  }
}

void Config::insert_leaf(const std::string& key, const YAML::Node& node, const std::string& origin,
                         const std::string& line) {
  if (given_.count(key) != 0) refuse(origin, "duplicate key '" + key + "'" + line);
  for (const auto& prefix : proper_prefixes(key)) {
    if (given_.count(prefix) != 0) refuse(origin, "key '" + key + "' conflicts with '" + prefix + "'" + line);
  }
  const auto below = given_.lower_bound(key + ".");
  if (below != given_.end() && starts_with(below->first, key + ".")) {
    refuse(origin, "key '" + key + "' conflicts with '" + below->first + "'" + line);
  }
  given_[key] = Given{node, origin};
}

// The value given at key, or nullptr when the default applies. Refuses a
// value where a section is needed and a section where a value is.
const Config::Given* Config::lookup(const std::string& key, const char* expected) {
  for (const auto& prefix : proper_prefixes(key)) {
    const auto it = given_.find(prefix);
    if (it == given_.end()) continue;
    // `material:` with every child commented out is an empty section.
    if (it->second.value.IsNull()) {
      it->second.used = true;
      continue;
    }
    refuse_value(it->second.origin, prefix, yaml_text(it->second.value),
                 "is not a section (reading '" + key + "')");
  }
  const auto it = given_.find(key);
  if (it != given_.end()) {
    it->second.used = true;
    // Null (`key: ~`, `--set key=`) is the default: how a pipeline clears
    // a value its preset gives.
    if (it->second.value.IsNull()) return nullptr;
    return &it->second;
  }
  const auto below = given_.lower_bound(key + ".");
  if (below != given_.end() && starts_with(below->first, key + ".")) {
    refuse(below->second.origin, key + " is a section (" + below->first + " = " + yaml_text(below->second.value) +
                                     "), not " + expected);
  }
  return nullptr;
}

void Config::record(const std::string& key, std::string rendered) {
  // Reading one key twice with different defaults, or as both a value and
  // a section, is a bug in the program, not bad input.
  const auto it = read_.find(key);
  if (it != read_.end() && it->second != rendered) {
    throw std::logic_error("config key '" + key + "' read twice with different values");
  }
  for (const auto& prefix : proper_prefixes(key)) {
    if (read_.count(prefix) != 0) throw std::logic_error("config key '" + prefix + "' read as a value and a section");
  }
  const auto below = read_.lower_bound(key + ".");
  if (below != read_.end() && starts_with(below->first, key + ".")) {
    throw std::logic_error("config key '" + key + "' read as a value and a section");
  }
  read_[key] = std::move(rendered);
}

double Config::get_double(const std::string& key, double default_value, Range range) {
  const Given* given = lookup(key, "a number");
  const double value = given ? checked_double(given->origin, key, given->value, range) : default_value;
  record(key, render_double(value));
  return value;
}

std::int64_t Config::get_int(const std::string& key, std::int64_t default_value, Range range) {
  const Given* given = lookup(key, "an integer");
  std::int64_t value = default_value;
  if (given) {
    const auto parsed = given->value.IsScalar() ? parse_int(given->value.Scalar(), value) : NumberParse::not_a_number;
    if (parsed == NumberParse::not_a_number) refuse_value(given->origin, key, yaml_text(given->value), "is not an integer");
    if (parsed == NumberParse::out_of_range) refuse_value(given->origin, key, yaml_text(given->value), "is too large for an integer");
    if (!range.contains(static_cast<double>(value))) {
      refuse_value(given->origin, key, yaml_text(given->value), "is outside the allowed range " + range.describe());
    }
  }
  record(key, std::to_string(value));
  return value;
}

bool Config::get_bool(const std::string& key, bool default_value) {
  const Given* given = lookup(key, "true or false");
  bool value = default_value;
  if (given && !YAML::convert<bool>::decode(given->value, value)) {
    refuse_value(given->origin, key, yaml_text(given->value), "is not true or false");
  }
  record(key, value ? "true" : "false");
  return value;
}

std::string Config::get_string(const std::string& key, const std::string& default_value) {
  const Given* given = lookup(key, "a string");
  std::string value = default_value;
  if (given) {
    if (!given->value.IsScalar()) refuse_value(given->origin, key, yaml_text(given->value), "is not a string");
    value = given->value.Scalar();
  }
  record(key, render_string(value));
  return value;
}

std::string Config::get_choice(const std::string& key, const std::vector<std::string>& allowed,
                               bool omit_default) {
  if (allowed.empty()) throw std::logic_error("config key '" + key + "' has no choices");
  const Given* given = lookup(key, "a string");
  std::string value = allowed.front();
  if (given) {
    if (!given->value.IsScalar()) refuse_value(given->origin, key, yaml_text(given->value), "is not a string");
    value = given->value.Scalar();
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      std::string choices;
      for (std::size_t k = 0; k < allowed.size(); ++k) choices += (k ? ", " : "") + allowed[k];
      refuse_value(given->origin, key, yaml_text(given->value), "is not one of " + choices);
    }
  }
  if (!(omit_default && value == allowed.front())) record(key, render_string(value));
  return value;
}

std::optional<std::string> Config::get_optional_string(const std::string& key) {
  const Given* given = lookup(key, "a string");
  std::optional<std::string> value;
  if (given && !given->value.IsNull()) {
    if (!given->value.IsScalar()) refuse_value(given->origin, key, yaml_text(given->value), "is not a string");
    value = given->value.Scalar();
  }
  record(key, value ? render_string(*value) : "null");
  return value;
}

std::vector<double> Config::get_double_list(const std::string& key, std::vector<double> default_value,
                                            Range element_range, bool strictly_increasing) {
  const Given* given = lookup(key, "a list of numbers");
  std::vector<double> values = std::move(default_value);
  if (given) {
    if (!given->value.IsSequence()) {
      refuse_value(given->origin, key, yaml_text(given->value), "is not a list of numbers such as [1, 2]");
    }
    values.clear();
    for (std::size_t i = 0; i < given->value.size(); ++i) {
      const std::string element = key + "[" + std::to_string(i) + "]";
      values.push_back(checked_double(given->origin, element, given->value[i], element_range));
    }
    for (std::size_t i = 1; strictly_increasing && i < values.size(); ++i) {
      if (!(values[i] > values[i - 1])) {
        refuse_value(given->origin, key, yaml_text(given->value),
                     "is not strictly increasing (element " + std::to_string(i) + ")");
      }
    }
  }
  std::string rendered = "[";
  for (std::size_t i = 0; i < values.size(); ++i) rendered += (i ? ", " : "") + render_double(values[i]);
  record(key, rendered + "]");
  return values;
}

bool Config::has(const std::string& key) const {
  const auto it = given_.find(key);
  if (it != given_.end()) return !it->second.value.IsNull();
  const auto below = given_.lower_bound(key + ".");
  return below != given_.end() && starts_with(below->first, key + ".");
}

void Config::require_all_used(const std::vector<std::string>& other_sections) const {
  std::string errors;
  for (const auto& [key, given] : given_) {
    if (given.used) continue;
    const std::string top = key.substr(0, key.find('.'));
    if (std::find(other_sections.begin(), other_sections.end(), top) != other_sections.end()) continue;
    std::string line = given.origin + ": unknown key '" + key + "'";
    // The closest key a getter read, if it is close enough to be a typo.
    const std::string* best = nullptr;
    std::size_t best_distance = std::max<std::size_t>(3, key.size() / 3) + 1;
    for (const auto& entry : read_) {
      const std::size_t distance = edit_distance(key, entry.first);
      if (distance < best_distance) {
        best_distance = distance;
        best = &entry.first;
      }
    }
    if (best) line += " (did you mean '" + *best + "'?)";
    errors += (errors.empty() ? "" : "\n") + line;
  }
  if (!errors.empty()) throw InputError(errors);
}

std::string Config::resolved_yaml() const {
  Section root;
  for (const auto& [key, rendered] : read_) {
    Section* section = &root;
    std::size_t start = 0;
    for (auto dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
      section = &section->children[key.substr(start, dot - start)];
      start = dot + 1;
    }
    section->children[key.substr(start)].value = rendered;
  }
  if (root.children.empty()) return "{}\n";
  std::string out;
  emit(root, 0, out);
  return out;
}

const std::string& Config::source() const { return source_; }

}  // namespace triax::io
