#include "fit/peaks.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "io/config.hpp"
#include "io/artifact_file.hpp"
#include "io/units.hpp"
#include "io/text_file.hpp"

namespace triax::fit {
namespace {

// The three quantities with the ranges a drained compression test gives
// them (q/p < 3 while the lateral stress is positive).
struct Quantity {
  const char* column;
  io::Range range;
  const char* units;
};
constexpr std::size_t kFines = 0, kPressure = 1, kRatio = 2;
const std::array<Quantity, 3> kQuantities = {{
    {"fines_content", {0.0, 1.0, true, false}, " (a fraction)"},
    {"confining_pressure_kpa", {0.0, INFINITY, false, false}, " kPa"},
    {"peak_stress_ratio", {0.0, 3.0, false, false}, " (q/p)"},
}};

void check_range(const Quantity& q, double value, const std::string& where) {
  if (!std::isfinite(value)) throw InputError(where + ": " + q.column + " is not a finite number");
  if (!q.range.contains(value)) {
    std::ostringstream m;
    m << where << ": " << q.column << " = " << value << " is outside the allowed range " << q.range.describe()
      << q.units;
    throw InputError(m.str());
  }
}

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

std::string needed_columns() {
  return std::string(kQuantities[kFines].column) + ", " + kQuantities[kPressure].column + " and " +
         kQuantities[kRatio].column;
}

}  // namespace

std::string input_label(std::size_t input) { return "--in[" + std::to_string(input) + "]"; }

bool is_hdf5_file(const std::string& path) {
  static constexpr char kSignature[8] = {'\x89', 'H', 'D', 'F', '\r', '\n', '\x1a', '\n'};
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  return in.read(head, sizeof head) && std::equal(head, head + 8, kSignature);
}

std::vector<Peak> read_peaks_csv(const std::string& path, std::size_t input) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the CSV of peaks");
  std::string line;
  int number = 0;
  // The header: the first non-blank line.
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);  // a spreadsheet's UTF-8 mark
    if (!blank(line)) break;
  }
  if (blank(line)) throw InputError(path + ": empty file, expected a header line naming the columns " + needed_columns());
  const std::string at_header = path + ":" + std::to_string(number);
  const std::vector<std::string> header = io::split_csv_line(line);
  std::array<std::size_t, 3> column{};
  for (std::size_t k = 0; k < kQuantities.size(); ++k) {
    const auto count = std::count(header.begin(), header.end(), kQuantities[k].column);
    if (count == 0)
      throw InputError(at_header + ": the header lacks the column " + kQuantities[k].column + " (needed: " +
                       needed_columns() + "; found: " + line + ")");
    if (count > 1) throw InputError(at_header + ": the header names the column " + kQuantities[k].column + " twice");
    column[k] = static_cast<std::size_t>(std::find(header.begin(), header.end(), kQuantities[k].column) - header.begin());
  }

  std::vector<Peak> peaks;
  while (std::getline(in, line)) {
    ++number;
    if (blank(line)) continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> cells = io::split_csv_line(line);
    std::array<double, 3> value{};
    for (std::size_t k = 0; k < kQuantities.size(); ++k) {
      const Quantity& q = kQuantities[k];
      if (column[k] >= cells.size())
        throw InputError(where + ": the column " + q.column + " is missing (the line has " +
                         std::to_string(cells.size()) + " cells, the header " + std::to_string(header.size()) + ")");
      const std::string& cell = cells[column[k]];
      char* end = nullptr;
      errno = 0;
      value[k] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(value[k]))
        throw InputError(where + ": column " + q.column + " = '" + cell + "' is not a finite number");
      check_range(q, value[k], where);
    }
    peaks.push_back({value[kFines], value[kPressure], value[kRatio], input, input_label(input) + " line " + std::to_string(number)});
  }
  if (peaks.empty()) throw InputError(path + ": no peaks after the header (one row per test expected)");
  return peaks;
}

Peak read_shear_peak(const std::string& path, std::size_t input) {
  if (!io::has_attribute(path, "/", "stage"))
    throw InputError(path + ": no root attribute stage: not a triax artifact (expected a triax-shear artifact or a CSV of peaks)");
  const std::string stage = io::read_string_attribute(path, "/", "stage");
  if (stage != "shear")
    throw InputError(path + ": a \"" + stage + "\" artifact, not a shear test (stage \"shear\", written by triax-shear)");
  Peak peak;
  peak.input = input;
  peak.source = input_label(input);
  peak.fines_content = io::read_double_attribute(path, "/", "fines_content");
  peak.confining_pressure_kpa = io::read_double_attribute(path, "/", "confining_pressure") / io::pa_per_kpa;
  peak.peak_stress_ratio = io::read_double_attribute(path, "/", "peak_stress_ratio");
  const std::string where = path + " (root attributes)";
  check_range(kQuantities[kFines], peak.fines_content, where);
  check_range(kQuantities[kPressure], peak.confining_pressure_kpa, where);
  check_range(kQuantities[kRatio], peak.peak_stress_ratio, where);
  return peak;
}

std::vector<Peak> read_peaks(const std::string& path, std::size_t input) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw InputError(path + ": no such file");
  if (std::filesystem::is_directory(path, error)) throw InputError(path + ": is a directory, not a file of peaks");
  if (is_hdf5_file(path)) return {read_shear_peak(path, input)};
  return read_peaks_csv(path, input);
}

}  // namespace triax::fit
