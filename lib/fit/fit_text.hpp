#pragma once
// The two texts of a fit: fit.yaml (INTERFACES.md, "Fits (fit)"; every
// number in "%.10g", so the same fit gives the same bytes) and the short
// summary triax-fit prints.
//
// fit.yaml:
//   eq10: {A: {value, stderr}, a_f_kpa: {..}, b_f_kpa: {..}, c_f: {..},
//          eta_f: {..}, r2, rmse, points, residuals: [..] (the /peaks order)}
//         or null, with eq10_skipped: "why" beside it
//   eq9:  - {fines_content, A1: {value, stderr}, p1_kpa: {..}, eta0: {..},
//            r2, rmse, points, distinct_pressures, residuals: [..]}
//         ([] when no group is determined)
//   eq9_undetermined: - {fines_content, points, reason: "why"}
//         (fit.undetermined = skip; [] when none)
//   trends: {p1_slope_kpa, eta0_slope, p1_decreasing, eta0_increasing}
//           (null with a single fines content)
//   peaks: {fines_content: [..], confining_pressure_kpa: [..],
//           peak_stress_ratio: [..]} (the fit order)
#include <string>

#include "fit/failure_criteria.hpp"

namespace triax::fit {

std::string fit_yaml(const FailureCriteriaFit& fit);
std::string fit_summary(const FailureCriteriaFit& fit);

}  // namespace triax::fit
