#include "report/report_artifact.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

namespace triax::report {
namespace {

void write_figure_list(io::ArtifactWriter& writer, const std::vector<Figure>& figures) {
  std::vector<std::string> names;
  std::vector<std::int32_t> series;
  for (const Figure& f : figures) {
    names.push_back(f.name);
    series.push_back(static_cast<std::int32_t>(f.series.size()));
  }
  writer.write_int32s("/figures/series", {series.size()}, series, "1");
  if (!names.empty()) writer.set_attribute("/figures", "names", names);
}

}  // namespace

void write_report_artifact(io::ArtifactWriter& writer, const StudyInputs& study, const ReportTables& tables,
                           const std::vector<Figure>& figures, const Published& published) {
  writer.set_attribute("/", "stage", "report");
  writer.set_attribute("/", "figures", figures.size());
  writer.set_attribute("/", "input_count", study.files.size());  // "inputs" is the provenance: their hashes

  std::vector<std::vector<double>> rows;
  std::vector<std::string> quantities;
  for (const ComparedValue& c : tables.compared) {
    rows.push_back({c.fines_content, c.confining_pressure_kpa, c.published, c.run, double(c.input)});
    quantities.push_back(c.quantity);
  }
  writer.write_table("/compared", {"fines_content", "confining_pressure_kpa", "published", "run", "input"}, rows,
                     {"1", "kPa", "1", "1", "1"});
  writer.set_attribute("/compared", "quantities", quantities);

  rows.clear();
  for (const ShearRun& s : study.shears)
    rows.push_back({s.fines_content, s.confining_pressure / 1e3, s.peak_stress_ratio, double(s.input)});
  writer.write_table("/peaks", {"fines_content", "confining_pressure_kpa", "peak_stress_ratio", "input"}, rows,
                     {"1", "kPa", "1", "1"});

  write_figure_list(writer, figures);

  const Eq10Published& e = published.eq10;
  writer.create_group("/published_eq10");
  for (const auto& [name, value] : {std::pair{"A", e.A}, std::pair{"a_f_kpa", e.a_f_kpa}, std::pair{"b_f_kpa", e.b_f_kpa},
                                    std::pair{"c_f", e.c_f}, std::pair{"eta_f", e.eta_f}, std::pair{"r2", e.r2}})
    writer.set_attribute("/published_eq10", name, value);
}

void write_convergence_artifact(io::ArtifactWriter& writer, const std::vector<ConvergenceRun>& runs,
                                const std::vector<ConvergenceGroup>& groups, const std::vector<Figure>& figures) {
  writer.set_attribute("/", "stage", "report");
  writer.set_attribute("/", "layout", "convergence");
  writer.set_attribute("/", "figures", figures.size());
  writer.set_attribute("/", "input_count", runs.size());
  std::vector<std::vector<double>> rows;
  for (const ConvergenceGroup& g : groups)
    rows.push_back({g.fines_content, g.pressure_kpa, g.cell_over_d_max, g.inertial_number, double(g.runs.size()),
                    g.particles, g.initial_void_ratio, g.peak_mean, g.peak_sd, g.peak_strain_mean,
                    g.final_stress_ratio_mean, g.final_volumetric_strain_mean, g.peak_minus_slowest,
                    g.peak_minus_largest});
  writer.write_table("/groups",
                     {"fines_content", "confining_pressure_kpa", "cell_over_d_max", "inertial_number", "tests",
                      "particles", "initial_void_ratio", "peak_stress_ratio", "peak_stress_ratio_sd",
                      "peak_axial_strain", "final_stress_ratio", "final_volumetric_strain", "peak_minus_slowest",
                      "peak_minus_largest"},
                     rows, {"1", "kPa", "1", "1", "1", "1", "1", "1", "1", "1", "1", "1", "1", "1"});
  // Which stiffness each row used, when not all used the study's (so that
  // a report of those keeps its bytes).
  std::vector<std::string> stiffnesses;
  for (const ConvergenceGroup& g : groups) stiffnesses.push_back(g.stiffness);
  if (std::any_of(stiffnesses.begin(), stiffnesses.end(), [](const std::string& r) { return r != "ball_property"; }))
    writer.set_attribute("/groups", "stiffness", stiffnesses);
  rows.clear();
  for (const ConvergenceRun& r : runs) {
    const NetworksAtPeak at = networks_at_peak(r);
    rows.push_back({r.fines_content, r.confining_pressure / 1e3, r.cell_over_d_max, r.inertial_number, r.strain_rate,
                    double(r.particles), r.peak_stress_ratio, r.peak_axial_strain, at.cc, at.cf, at.ff,
                    double(r.input)});
  }
  writer.write_table("/runs",
                     {"fines_content", "confining_pressure_kpa", "cell_over_d_max", "inertial_number", "strain_rate",
                      "particles", "peak_stress_ratio", "peak_axial_strain", "stress_ratio_cc_at_peak",
                      "stress_ratio_cf_at_peak", "stress_ratio_ff_at_peak", "input"},
                     rows, {"1", "kPa", "1", "1", "1/s", "1", "1", "1", "1", "1", "1", "1"});
  write_figure_list(writer, figures);
}

}  // namespace triax::report
