#pragma once
// fit.h5: the layout triax-fit writes (README.md, "triax-fit"). Units in
// every dataset's "units" attribute; residuals are observed - fitted.
//
//   root attributes: provenance, stage "fit", peaks (count), fines_contents
//     (count of Eq. 9 groups), eq10_fitted (1 or 0), eq10_skipped (why not,
//     only when 0)
//   /peaks           table, one row per peak in fit order (ascending f_c,
//                    then sigma_c, ties in input order): fines_content (1),
//                    confining_pressure_kpa (kPa), peak_stress_ratio (1),
//                    group (the /eq9/<k> it belongs to; -1 in an
//                    undetermined group), input (the --in index it came
//                    from), eq9_residual (1; NaN in an undetermined group),
//                    eq10_residual (1; NaN without Eq. 10)
//   /eq9             attributes groups (count of determined groups),
//                    undetermined_groups (count) and, with 2 or more groups,
//                    p1_slope_kpa (kPa per unit f_c), eta0_slope (1),
//                    p1_decreasing, eta0_increasing (1 or 0)
//   /eq9/<k>         k = 0, 1, ... in ascending f_c; attributes
//                    fines_content (the group's mean), A1, A1_stderr,
//                    p1_kpa, p1_kpa_stderr, eta0, eta0_stderr, r2, rmse,
//                    ssr, residual_variance, points, distinct_pressures;
//                    datasets covariance float64 [3,3] (order A1, p1_kpa,
//                    eta0), residuals float64 [n], rows int32 [n] (into /peaks)
//   /eq9_undetermined/<k>  k = 0, 1, ... in ascending f_c (fit.undetermined
//                    = skip; the group is empty without): attributes
//                    fines_content (mean), points, reason (string)
//   /eq10            (when fitted) attributes A, A_stderr, a_f_kpa,
//                    a_f_kpa_stderr, b_f_kpa, b_f_kpa_stderr, c_f,
//                    c_f_stderr, eta_f, eta_f_stderr, r2, rmse, ssr,
//                    residual_variance, points; datasets covariance
//                    float64 [5,5] (order A, a_f_kpa, b_f_kpa, c_f, eta_f),
//                    residuals float64 [n] (the /peaks order)
#include "fit/failure_criteria.hpp"
#include "io/artifact_file.hpp"

namespace triax::fit {

// Everything but the provenance, into an open writer (the caller commits).
void write_fit_artifact(io::ArtifactWriter& writer, const FailureCriteriaFit& fit);

}  // namespace triax::fit
