#pragma once
// The nonlinear least-squares fits of the two criteria (Ceres, Levenberg-
// Marquardt, exact derivatives by automatic differentiation) and their
// statistics. Unweighted: every peak counts alike, so the parameter
// covariance is s^2 (J^T J)^-1 with s^2 = SSR / (n - p), J the Jacobian
// of the residuals at the solution (ceres::Covariance gives (J^T J)^-1).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "fit/peaks.hpp"

namespace triax::fit {

struct LeastSquaresFit {
  std::vector<double> values;           // in the criterion's kNames order
  std::vector<double> standard_errors;  // sqrt of the covariance's diagonal
  std::vector<double> covariance;       // p x p, row-major, scaled by s^2
  std::vector<double> residuals;        // observed - fitted, one per peak in the given order
  double ssr = 0.0;                     // sum of squared residuals
  double r2 = 0.0;                      // 1 - SSR / SST (SST about the mean)
  double rmse = 0.0;                    // sqrt(SSR / n)
  double residual_variance = 0.0;       // s^2 = SSR / (n - p)
  std::size_t points = 0;
  std::size_t start = 0;  // which starting value led to the kept solution
  int iterations = 0;     // of that solve
};

// Solve from each start (each must give a positive decay pressure at every
// peak; the solve keeps it positive: a step that would not is rejected),
// keep the lowest SSR (the first of equal ones), and compute its
// covariance. `what` names the fit in messages ("Eq. 9 at f_c = 0.1 ...").
// The caller checks n > p. Throws InputError when the covariance is
// singular (the data do not determine the parameters), std::runtime_error
// when no solve succeeds.
LeastSquaresFit least_squares_eq9(const std::vector<Peak>& peaks, const std::vector<std::array<double, 3>>& starts,
                                  const std::string& what);
LeastSquaresFit least_squares_eq10(const std::vector<Peak>& peaks, const std::vector<std::array<double, 5>>& starts,
                                   const std::string& what);

}  // namespace triax::fit
