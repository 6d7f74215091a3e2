#include "pipeline/golden_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>

#include "io/text_file.hpp"
#include "pipeline/runs_file.hpp"
#include "pipeline/scalar_number.hpp"

namespace triax::pipeline {
namespace {

double number_of(const SourceNode& node, const SourceLocation& fallback, const std::string& what) {
  const std::string text = scalar_text(node, fallback, what, "a number");
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (text == ".inf" || text == "+.inf" || text == ".Inf") return std::numeric_limits<double>::infinity();
  if (text == "-.inf" || text == "-.Inf") return -std::numeric_limits<double>::infinity();
  const std::optional<double> value = decimal_number(text);
  if (!value) fail(node.where(fallback), what + " must be a number, not " + text);
  return *value;
}

std::vector<double> values_of(const SourceNode& node, const SourceLocation& fallback, const std::string& what) {
  if (!node.node.IsSequence()) return {number_of(node, fallback, what)};
  std::vector<double> values;
  for (const YAML::Node& item : node.node) values.push_back(number_of({item, node.file}, fallback, what + "[]"));
  return values;
}

}  // namespace

std::string number_text(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

GoldenFile read_golden_file(const std::string& path) {
  GoldenFile golden;
  for (const RunsFileEntry& run : read_runs_file(path, "the golden file", {"output", "quantities"})) {
    const std::string where = "runs." + run.id;
    GoldenRun entry;
    for (const MapEntry& field : run.fields) {
      if (field.key == "output") {
        entry.output = scalar_text(field.value, field.key_at, where + ".output", "a hash");
        continue;
      }
      for (const MapEntry& quantity : map_entries(field.value, field.key_at, where + ".quantities"))
        entry.quantities[quantity.key] = values_of(quantity.value, quantity.key_at, where + ".quantities." + quantity.key);
    }
    if (entry.output.empty()) fail(run.at, where + ".output is missing");
    golden.runs[run.id] = std::move(entry);
  }
  return golden;
}

std::string golden_file_text(const GoldenFile& golden) {
  return runs_file_text("blessed by `triax bless`: the reference `triax check` compares with", golden.runs,
                        [](YAML::Emitter& yaml, const GoldenRun& run) {
                          yaml << YAML::Key << "output" << YAML::Value << YAML::DoubleQuoted << run.output;
                          if (run.quantities.empty()) return;
                          yaml << YAML::Key << "quantities" << YAML::Value << YAML::BeginMap;
                          for (const auto& [name, values] : run.quantities) {
                            yaml << YAML::Key << name << YAML::Value;
                            if (values.size() == 1) {
                              yaml << number_text(values.front());
                              continue;
                            }
                            yaml << YAML::Flow << YAML::BeginSeq;
                            for (const double v : values) yaml << number_text(v);
                            yaml << YAML::EndSeq;
                          }
                          yaml << YAML::EndMap;
                        });
}

void write_golden_file(const std::string& path, const GoldenFile& golden) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (!parent.empty()) std::filesystem::create_directories(parent, error);
  io::write_text_atomically(path, golden_file_text(golden));
}

}  // namespace triax::pipeline
