#pragma once
// Text outputs beside an artifact (CSV tables, YAML summaries, run
// records), written like the artifacts themselves: to a temporary name,
// then renamed, so a reader never sees half a file.
#include <string>
#include <vector>

namespace triax::io {

// Writes `text` to PATH.tmp-<pid> and renames it to PATH; on failure
// removes the temporary file and throws std::runtime_error naming PATH.
void write_text_atomically(const std::string& path, const std::string& text);

// A file beside the artifact `out`: its path with a trailing ".h5"
// replaced by `suffix` (micro.h5 -> micro.summary.csv for ".summary.csv"),
// or `suffix` appended when it has no ".h5".
std::string sibling_path(const std::string& out, const std::string& suffix);

// A CSV table: a header line, then one line per row; strings as given,
// numbers with 10 significant digits (NaN as "nan"). Every row has one cell
// per column.
struct CsvTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;

  void add_row(std::vector<std::string> cells);
  std::string text() const;
};
std::string csv_number(double value);

// The cells of one CSV line, split at commas and trimmed of blanks; a
// trailing comma gives a trailing empty cell. (No quoting: triax's CSVs
// hold numbers and plain words.)
std::vector<std::string> split_csv_line(const std::string& line);

// Text safe inside XML/HTML element text and double-quoted attributes
// (& < > " escaped): the XDMF files and the report's HTML page.
std::string xml_escaped(const std::string& s);

}  // namespace triax::io
