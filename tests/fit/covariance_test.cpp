// The reported covariance against a brute-force one: a central-difference
// Jacobian of the residuals at the fitted parameters, s^2 (J^T J)^-1 with
// s^2 = SSR / (n - p), inverted with Eigen here (independent of Ceres).
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <vector>

#include "fit/criteria.hpp"
#include "fit/failure_criteria.hpp"
#include "synthetic_peaks.hpp"

namespace triax::fit {
namespace {

template <class Criterion>
Eigen::MatrixXd brute_force_covariance(const std::vector<Peak>& peaks, const std::vector<double>& values) {
  constexpr auto P = static_cast<Eigen::Index>(Criterion::kParameters);
  const auto n = static_cast<Eigen::Index>(peaks.size());
  const auto residual = [&](const std::vector<double>& q, Eigen::Index i) {
    const Peak& p = peaks[static_cast<std::size_t>(i)];
    return p.peak_stress_ratio - Criterion::stress_ratio(q.data(), p.fines_content, p.confining_pressure_kpa);
  };
  Eigen::MatrixXd J(n, P);
  for (Eigen::Index k = 0; k < P; ++k) {
    const double h = 1e-5 * std::max(std::abs(values[static_cast<std::size_t>(k)]), 1e-3);
    std::vector<double> up = values, down = values;
    up[static_cast<std::size_t>(k)] += h;
    down[static_cast<std::size_t>(k)] -= h;
    for (Eigen::Index i = 0; i < n; ++i) J(i, k) = (residual(up, i) - residual(down, i)) / (2 * h);
  }
  double ssr = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) ssr += residual(values, i) * residual(values, i);
  const double s2 = ssr / static_cast<double>(n - P);
  return s2 * (J.transpose() * J).inverse();
}

template <class Criterion>
void expect_same_covariance(const std::vector<Peak>& peaks, const LeastSquaresFit& fit) {
  constexpr std::size_t P = Criterion::kParameters;
  const Eigen::MatrixXd expected = brute_force_covariance<Criterion>(peaks, fit.values);
  ASSERT_EQ(fit.covariance.size(), P * P);
  for (std::size_t i = 0; i < P; ++i) {
    EXPECT_NEAR(fit.standard_errors[i], std::sqrt(expected(i, i)), 1e-5 * std::sqrt(expected(i, i)))
        << Criterion::kNames[i];
    for (std::size_t j = 0; j < P; ++j) {
      const auto ei = static_cast<Eigen::Index>(i), ej = static_cast<Eigen::Index>(j);
      // Relative to the scale of the element: sqrt(C_ii C_jj).
      const double scale = std::sqrt(expected(ei, ei) * expected(ej, ej));
      EXPECT_NEAR(fit.covariance[i * P + j], expected(ei, ej), 1e-5 * scale)
          << Criterion::kNames[i] << ", " << Criterion::kNames[j];
    }
  }
}

TEST(Covariance, Eq10MatchesTheBruteForceOne) {
  const FailureCriteriaFit fit =
      fit_failure_criteria(testing::study_peaks(testing::kPublishedEq10, 0.01, 7), FitSettings{});
  ASSERT_TRUE(fit.eq10);
  expect_same_covariance<Eq10>(fit.peaks, *fit.eq10);
}

TEST(Covariance, Eq9MatchesTheBruteForceOne) {
  const FailureCriteriaFit fit =
      fit_failure_criteria(testing::study_peaks(testing::kFallingEq10, 0.01, 8), FitSettings{});
  for (const Eq9Fit& g : fit.eq9) {
    std::vector<Peak> peaks;
    for (std::size_t k : g.group.members) peaks.push_back(fit.peaks[k]);
    expect_same_covariance<Eq9>(peaks, g.fit);
  }
}

}  // namespace
}  // namespace triax::fit
