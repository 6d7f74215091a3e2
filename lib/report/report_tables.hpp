#pragma once
// The report's tables: this run's numbers beside the study's (Table 3, the
// quoted values, the Eq. 10 fit), every run number followed by the input
// it came from ("0.573 [4]": --in[4], listed with its hash and program
// version in the inputs table). Cells are text, ready for the page; the
// numbers also go into report.h5 (report_artifact.hpp) for golden checks.
#include <string>
#include <vector>

#include "report/published.hpp"
#include "report/study_inputs.hpp"

namespace triax::report {

struct TextTable {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::string note;  // below the table: what the columns mean, what is missing
};

// The numbers of the comparison tables, for report.h5.
struct ComparedValue {
  std::string quantity;      // "initial_void_ratio", "peak_stress_ratio", ...
  double fines_content = 0;  // the paper's
  double confining_pressure_kpa = 0;
  double published = 0;
  double run = 0;            // NaN: this run has no such test
  long input = -1;           // --in index of the run value, -1 none
};

struct ReportTables {
  std::vector<TextTable> tables;          // in page order
  std::vector<ComparedValue> compared;    // Table 3's e0 and the quotes
};

ReportTables report_tables(const StudyInputs& study, const Published& published, double fines_tolerance);

// Every test's peak as CSV (kPeaksCsvHeader, values to 17 digits): the
// study report's peaks.csv; the reference study's is compiled in
// (Published::reference_peaks).
std::string peaks_csv(const StudyInputs& study);

// Table cells: "0.5731" to `significant` digits, "+0.012" to `decimals`
// places (a difference); "—" for NaN or infinity.
std::string number(double value, int significant = 4);
std::string signed_number(double value, int decimals = 3);
extern const char* const kNone;

// "0.5731 [4]": a value with its source input; "—" for NaN.
std::string cited(double value, long input, int significant = 4);

}  // namespace triax::report
