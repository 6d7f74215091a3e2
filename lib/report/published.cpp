#include "report/published.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "io/text_file.hpp"

namespace triax::report {

// Defined in the CMake-generated published_data.cpp: the data/ files' text.
extern const char* const kTable3Csv;
extern const char* const kEq10Yaml;
extern const char* const kQuotesCsv;
extern const char* const kTable3MeasuredCsv;
extern const char* const kReferencePeaksCsv;

namespace {

// The rows of a CSV text as cells, the header checked against `columns`.
std::vector<std::vector<std::string>> csv_rows(const std::string& csv, const std::string& origin,
                                               const std::vector<std::string>& columns) {
  std::istringstream in(csv);
  std::string line;
  if (!std::getline(in, line) || io::split_csv_line(line) != columns) {
    std::string expected;
    for (const std::string& c : columns) expected += (expected.empty() ? "" : ",") + c;
    throw InputError(origin + ":1: expected the header " + expected);
  }
  std::vector<std::vector<std::string>> rows;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> cells = io::split_csv_line(line);
    if (cells.size() != columns.size())
      throw InputError(origin + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) + " cells, expected " +
                       std::to_string(columns.size()));
    cells.push_back(std::to_string(number));  // the line number, for errors below
    rows.push_back(std::move(cells));
  }
  return rows;
}

double number(const std::vector<std::string>& row, std::size_t k, const std::string& origin,
              const std::vector<std::string>& columns) {
  const std::string& cell = row[k];
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(cell.c_str(), &end);
  if (cell.empty() || *end != '\0' || errno != 0)
    throw InputError(origin + ":" + row.back() + ": " + columns[k] + " = \"" + cell + "\" is not a number");
  return v;
}

}  // namespace

std::vector<Table3Row> parse_table3(const std::string& csv, const std::string& origin) {
  const std::vector<std::string> columns = {"fines_content",  "total_particles", "coarse_particles",
                                            "fine_particles", "initial_void_ratio_10kpa"};
  std::vector<Table3Row> table;
  for (const auto& row : csv_rows(csv, origin, columns)) {
    Table3Row r;
    r.fines_content = number(row, 0, origin, columns);
    r.total = static_cast<long>(number(row, 1, origin, columns));
    r.coarse = static_cast<long>(number(row, 2, origin, columns));
    r.fine = static_cast<long>(number(row, 3, origin, columns));
    r.initial_void_ratio = number(row, 4, origin, columns);
    table.push_back(r);
  }
  return table;
}

std::vector<Table3Measured> parse_table3_measured(const std::string& csv, const std::string& origin) {
  const std::vector<std::string> columns = {"fines_content", "coarse_count",     "fine_count", "cell_over_d_max",
                                            "void_ratio",    "void_ratio_paper", "steps",      "seed",
                                            "size_spread"};
  std::vector<Table3Measured> table;
  for (const auto& row : csv_rows(csv, origin, columns)) {
    Table3Measured r;
    r.fines_content = number(row, 0, origin, columns);
    r.coarse = static_cast<long>(number(row, 1, origin, columns));
    r.fine = static_cast<long>(number(row, 2, origin, columns));
    r.cell_over_d_max = number(row, 3, origin, columns);
    r.void_ratio = number(row, 4, origin, columns);
    r.void_ratio_paper = number(row, 5, origin, columns);
    r.steps = static_cast<long>(number(row, 6, origin, columns));
    r.seed = static_cast<long>(number(row, 7, origin, columns));
    r.size_spread = number(row, 8, origin, columns);
    table.push_back(r);
  }
  return table;
}

const char* const kPeaksCsvHeader = "fines_content,confining_pressure_kpa,peak_stress_ratio,peak_axial_strain";

std::vector<ReferencePeak> parse_reference_peaks(const std::string& csv, const std::string& origin) {
  const std::vector<std::string> columns = io::split_csv_line(kPeaksCsvHeader);
  std::vector<ReferencePeak> peaks;
  for (const auto& row : csv_rows(csv, origin, columns))
    peaks.push_back({number(row, 0, origin, columns), number(row, 1, origin, columns), number(row, 2, origin, columns),
                     number(row, 3, origin, columns)});
  return peaks;
}

Eq10Published parse_eq10(const std::string& yaml, const std::string& origin) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(origin + ": " + e.what());
  }
  const auto get = [&](const char* key) {
    const YAML::Node n = root[key];
    if (!n || !n.IsScalar()) throw InputError(origin + ": the key " + std::string(key) + " is missing");
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(origin + ":" + std::to_string(n.Mark().line + 1) + ": " + key + " is not a number");
    }
  };
  return {get("A"), get("a_f_kpa"), get("b_f_kpa"), get("c_f"), get("eta_f"), get("r2")};
}

std::vector<Quote> parse_quotes(const std::string& csv, const std::string& origin) {
  const std::vector<std::string> columns = {"quantity", "fines_content", "confining_pressure_kpa",
                                            "value",    "relation",      "source"};
  std::vector<Quote> quotes;
  for (const auto& row : csv_rows(csv, origin, columns)) {
    Quote q;
    q.quantity = row[0];
    q.fines_content = number(row, 1, origin, columns);
    q.confining_pressure_kpa = number(row, 2, origin, columns);
    q.value = number(row, 3, origin, columns);
    if (row[4] == "approx")
      q.relation = Quote::Relation::approx;
    else if (row[4] == "at_least")
      q.relation = Quote::Relation::at_least;
    else
      throw InputError(origin + ":" + row.back() + ": relation = \"" + row[4] + "\": expected approx or at_least");
    q.source = row[5];
    quotes.push_back(std::move(q));
  }
  return quotes;
}

const Published& published() {
  static const Published data = [] {
    try {
      Published p;
      p.table3 = parse_table3(kTable3Csv, "data/table3_specimens.csv");
      p.eq10 = parse_eq10(kEq10Yaml, "data/eq10_published_fit.yaml");
      p.quotes = parse_quotes(kQuotesCsv, "data/published_quotes.csv");
      p.table3_measured = parse_table3_measured(kTable3MeasuredCsv, "golden/table3.csv");
      p.reference_peaks = parse_reference_peaks(kReferencePeaksCsv, "golden/reference/peaks.csv");
      p.origin = "data/ (compiled into triax-report)";
      return p;
    } catch (const InputError& e) {
      throw std::logic_error(std::string("the published data compiled into this program is broken: ") + e.what());
    }
  }();
  return data;
}

}  // namespace triax::report
