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
//
// The convergence layout's (report.layout: convergence) instead:
//   root attributes: provenance, stage "report", layout "convergence",
//     figures, input_count
//   /groups     table, one row per group (convergence.hpp): fines_content,
//               confining_pressure_kpa, cell_over_d_max, inertial_number,
//               tests, particles, initial_void_ratio, peak_stress_ratio
//               (mean), peak_stress_ratio_sd, peak_axial_strain,
//               final_stress_ratio, final_volumetric_strain,
//               peak_minus_slowest, peak_minus_largest
//   /runs       table, one row per test in --in order: fines_content,
//               confining_pressure_kpa, cell_over_d_max, inertial_number,
//               strain_rate, particles, peak_stress_ratio,
//               peak_axial_strain, stress_ratio_{cc,cf,ff}_at_peak (the
//               paper's von Mises form; NaN when not recorded), input
//   /figures    as above
#include <vector>

#include "io/artifact_file.hpp"
#include "report/convergence.hpp"
#include "report/figure.hpp"
#include "report/published.hpp"
#include "report/report_tables.hpp"
#include "report/study_inputs.hpp"

namespace triax::report {

void write_report_artifact(io::ArtifactWriter& writer, const StudyInputs& study, const ReportTables& tables,
                           const std::vector<Figure>& figures, const Published& published);

void write_convergence_artifact(io::ArtifactWriter& writer, const std::vector<ConvergenceRun>& runs,
                                const std::vector<ConvergenceGroup>& groups, const std::vector<Figure>& figures);

}  // namespace triax::report
