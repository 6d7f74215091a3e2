#pragma once
// The configuration every triax program reads: a YAML file (--config) with
// command-line overrides (--set KEY=VALUE), looked up by dotted keys.
//
// The getters are the documentation of the keys: each names its key, its
// default (the study's value) and its allowed range, and records the value
// it used. resolved_yaml() turns those records into the canonical parameter
// text that goes into provenance and stage-run keys; require_all_used()
// refuses keys that no getter read, so that a typo is an error, not a
// silently ignored setting. Every bad input is a triax::InputError naming
// the file (or "--set"), the key, the value and the allowed range.
#include <yaml-cpp/node/node.h>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace triax::io {

// An interval of allowed values. Infinity is allowed only where an inclusive
// end is infinite: [0, inf] admits inf, [0, inf) does not. NaN never is.
struct Range {
  double min;
  double max;
  bool min_inclusive = true;
  bool max_inclusive = true;

  bool contains(double value) const;
  std::string describe() const;  // "[0, 1)", "(0, inf)"
};

class Config {
 public:
  // Empty: every getter returns its default. source() is "(defaults)".
  Config();

  // Reads a YAML mapping (nested; an empty file is all defaults).
  static Config from_file(const std::string& path);

  // "a.b.c=VALUE" with VALUE parsed as YAML; replaces whatever the file (or
  // an earlier set) gave at that key, creating the path if absent.
  void set(const std::string& key_equals_value);

  // Every getter: a key absent, or given as null (`key: ~`, `--set key=`),
  // takes the default, so a pipeline's `set:` can clear a preset's value.
  double get_double(const std::string& key, double default_value, Range range);
  // Only integer syntax is accepted: 1.5 and 2.0 are refused alike.
  std::int64_t get_int(const std::string& key, std::int64_t default_value, Range range);
  // true/false (and YAML's yes/no/on/off).
  bool get_bool(const std::string& key, bool default_value);
  std::string get_string(const std::string& key, const std::string& default_value);
  // One of `allowed`; the first is the default. Anything else is refused,
  // naming the choices. With omit_default the default is not recorded in
  // resolved_yaml(): for a key added after artifacts existed, so that a
  // run at its default keeps the name and bytes it had before the key.
  std::string get_choice(const std::string& key, const std::vector<std::string>& allowed,
                         bool omit_default = false);
  // Absent or null (`key: ~`, `--set key=`) gives nullopt.
  std::optional<std::string> get_optional_string(const std::string& key);
  // A YAML sequence of numbers, each within element_range; may be empty.
  std::vector<double> get_double_list(const std::string& key, std::vector<double> default_value,
                                      Range element_range, bool strictly_increasing);

  // Whether the file or a set gave a non-null value at key or below it.
  // Does not count as reading the key.
  bool has(const std::string& key) const;

  // Throws if a key given in the file or by --set was read by no getter,
  // suggesting the closest key that was read.
  // Keys under `other_sections` (top-level names, e.g. {"shear"}) are
  // left to the programs that own them: one preset file can configure every
  // stage, and each stage still refuses typos in its own sections.
  void require_all_used(const std::vector<std::string>& other_sections = {}) const;

  // Every key that was read, with its effective value (defaults included),
  // as nested block maps with sorted keys, doubles in "%.17g", lists in
  // flow style, strings double-quoted. Equal values give equal bytes, and
  // from_file() of this text reads back the same values.
  std::string resolved_yaml() const;

  // The file path, or "(defaults)".
  const std::string& source() const;

 private:
  // One value given in the file or by --set, flattened to its dotted key.
  struct Given {
    YAML::Node value;
    std::string origin;  // the file path, or "--set"
    bool used = false;
  };

  // line is " (line N)" for file keys, empty for --set.
  void insert_tree(const std::string& key, const YAML::Node& node, const std::string& origin,
                   const std::string& line);
  void insert_leaf(const std::string& key, const YAML::Node& node, const std::string& origin,
                   const std::string& line);
  const Given* lookup(const std::string& key, const char* expected);
  void record(const std::string& key, std::string rendered);

  std::string source_;
  std::map<std::string, Given> given_;        // leaves only; sections are implied by dots
  std::map<std::string, std::string> read_;   // key -> effective value as YAML text
};

}  // namespace triax::io
