#pragma once
// A golden file (golden/<plan name>.yaml): the blessed output hash of each
// run and the values of its checked quantities, written by `triax bless`,
// read by `triax check`.
//
//   runs:
//     consolidate[f=0.2]:
//       output: "5e0c..."
//       quantities:
//         void_ratio: 0.6523
//         /consolidation/void_ratio: [0.71, 0.68, 0.6523]
//
// Numbers are written in the shortest form that reads back to the same
// double (.nan, .inf, -.inf as YAML spells them); one value is a scalar.
#include <map>
#include <string>
#include <vector>

namespace triax::pipeline {

struct GoldenRun {
  std::string output;  // core::file_hash of the blessed out.h5
  std::map<std::string, std::vector<double>> quantities;
  bool operator==(const GoldenRun&) const = default;
};

struct GoldenFile {
  std::map<std::string, GoldenRun> runs;  // by run id
};

// An absent file has no runs. InputError "path:line:col: ..." for a
// malformed one.
GoldenFile read_golden_file(const std::string& path);
std::string golden_file_text(const GoldenFile& golden);
// Atomically, creating the directory if needed.
void write_golden_file(const std::string& path, const GoldenFile& golden);

// The shortest text that reads back to `value` ("0.1", "1e-07", ".nan").
std::string number_text(double value);

}  // namespace triax::pipeline
