#pragma once
// report.h5: the report's numbers, for `triax check` and for readers who
// want the comparison without the page (README.md, "triax-report").
//
//   root attributes: provenance, stage "report", figures (count drawn),
//     inputs (count)
//   /compared   table, one row per compared number (Table 3's e0, then the
//               quotes of data/published_quotes.csv, in file order):
//               fines_content (1, the paper's), confining_pressure_kpa
//               (kPa), published, run (NaN: no such test in this run),
//               input (the --in index of the run value, -1 none); string
//               attribute "quantities" names each row's quantity
//   /peaks      table, one row per shear test (ascending f_c, then
//               sigma_c): fines_content, confining_pressure_kpa,
//               peak_stress_ratio, input
//   /figures    attribute names (string array, in page order); dataset
//               series int32 [n] (legend entries drawn in each)
//   /published_eq10  attributes A, a_f_kpa, b_f_kpa, c_f, eta_f, r2
#include <vector>

#include "io/state_file.hpp"
#include "report/figure.hpp"
#include "report/published.hpp"
#include "report/report_tables.hpp"
#include "report/study_inputs.hpp"

namespace triax::report {

void write_report_artifact(io::ArtifactWriter& writer, const StudyInputs& study, const ReportTables& tables,
                           const std::vector<Figure>& figures, const Published& published);

}  // namespace triax::report
