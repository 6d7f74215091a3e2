#pragma once
// The study's figures (Figs. 5-10, 12, 14, 15, 17, 18 of the paper), built
// from a run's artifacts as plain Figure values. A figure whose artifacts
// are not among the inputs is not drawn, and the report says which and why.
#include <string>
#include <vector>

#include "report/figure.hpp"
#include "report/published.hpp"
#include "report/study_inputs.hpp"

namespace triax::report {

struct FigureSettings {
  // Figs. 10 and 14 are drawn at the sheared pressures nearest these
  // (the study's 20 and 200 kPa; nearest on a log scale).
  std::vector<double> curve_pressures_kpa = {20, 200};
  // Figs. 14 and 15 decompose the tests of the fines contents nearest
  // these (the study's 5 % and 20 %), leaving out f_c = 0.
  std::vector<double> subnetwork_fines = {0.05, 0.20};
  // Fig. 6 shows the consolidated state nearest this pressure (100 kPa).
  double coordination_pressure_kpa = 100;
};

struct FigurePlan {
  std::vector<Figure> figures;
  std::vector<std::string> not_drawn;  // "Fig. 6: needs triax-micro artifacts"
};

FigurePlan study_figures(const StudyInputs& study, const Published& published, const FigureSettings& settings);

// "f_c = 5%", "f_c = 12.5%": the legend label of a fines content.
std::string fines_label(double fines_content);

// File-name pieces: "fc5", "fc12p5"; "200kpa", "0p5kpa".
std::string fines_stem(double fines_content);
std::string kpa_stem(double pascals);

// The member of `available` nearest `wanted` on a log scale (both > 0);
// ties go to the smaller. `available` must not be empty.
double nearest_on_log_scale(const std::vector<double>& available, double wanted);

}  // namespace triax::report
