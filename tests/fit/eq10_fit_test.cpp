// Eq. 10 over the study's 7 x 10 grid: starting values, recovery of the
// published fit and of another plausible set from noise-free and noisy
// peaks, the coverage of the standard errors, and the Eq. 9 trends.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "fit/criteria.hpp"
#include "fit/failure_criteria.hpp"
#include "fit/starting_values.hpp"
#include "synthetic_peaks.hpp"

namespace triax::fit {
namespace {

using testing::kFallingEq10;
using testing::kPublishedEq10;
using testing::kStudyFines;
using testing::study_peaks;

TEST(Eq10Fit, ScanStartsNearTheTruth) {
  // The grid has 12 decay pressures a decade at each end of the f_c range:
  // neighbours 21 % apart; the linear part is then exact for that grid point.
  for (const auto& q : {kPublishedEq10, kFallingEq10}) {
    const std::array<double, 5> start = eq10_start_by_scan(study_peaks(q));
    const auto decay = [](const std::array<double, 5>& p, double f) { return p[1] * f + p[2]; };
    for (double f : {0.0, 0.3}) EXPECT_NEAR(decay(start, f) / decay(q, f), 1.0, 0.11) << f;
    EXPECT_NEAR(start[Eq10::A], q[Eq10::A], 0.05);
  }
}

TEST(Eq10Fit, NoiseFreePeaksGiveTheParametersBack) {
  for (const auto& q : {kPublishedEq10, kFallingEq10}) {
    const FailureCriteriaFit fit = fit_failure_criteria(study_peaks(q), FitSettings{});
    ASSERT_TRUE(fit.eq10);
    for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(fit.eq10->values[k] / q[k], 1.0, 1e-6) << Eq10::kNames[k];
    EXPECT_NEAR(fit.eq10->r2, 1.0, 1e-12);
    EXPECT_EQ(fit.eq10->points, 70u);
    // Eq. 9 at each f_c is Eq. 10 there: A1 = A, p1 = a_f f + b_f, eta0 = c_f f + eta_f.
    ASSERT_EQ(fit.eq9.size(), kStudyFines.size());
    for (const Eq9Fit& g : fit.eq9) {
      const double f = g.group.fines_content;
      EXPECT_NEAR(g.fit.values[Eq9::A1], q[Eq10::A], 1e-6 * std::abs(q[Eq10::A]));
      EXPECT_NEAR(g.fit.values[Eq9::p1_kpa], q[Eq10::a_f_kpa] * f + q[Eq10::b_f_kpa], 1e-4);
      EXPECT_NEAR(g.fit.values[Eq9::eta0], q[Eq10::c_f] * f + q[Eq10::eta_f], 1e-6);
    }
    // The trends are the lines of Eq. 10: slopes a_f and c_f exactly.
    ASSERT_TRUE(fit.trends);
    EXPECT_NEAR(fit.trends->p1_slope_kpa, q[Eq10::a_f_kpa], 1e-4);
    EXPECT_NEAR(fit.trends->eta0_slope, q[Eq10::c_f], 1e-6);
    EXPECT_EQ(fit.trends->p1_decreasing, q[Eq10::a_f_kpa] < 0);
    EXPECT_EQ(fit.trends->eta0_increasing, q[Eq10::c_f] > 0);
  }
}

TEST(Eq10Fit, NoisyPeaksGiveTheParametersWithinThreeStandardErrors) {
  for (const auto& q : {kPublishedEq10, kFallingEq10}) {
    const FailureCriteriaFit fit = fit_failure_criteria(study_peaks(q, 0.01, 2024), FitSettings{});
    ASSERT_TRUE(fit.eq10);
    for (std::size_t k = 0; k < 5; ++k) {
      std::printf("  %-8s %12.6g +- %-10.3g (true %g)\n", Eq10::kNames[k], fit.eq10->values[k],
                  fit.eq10->standard_errors[k], q[k]);
      EXPECT_GT(fit.eq10->standard_errors[k], 0.0);
      EXPECT_LT(std::abs(fit.eq10->values[k] - q[k]), 3.0 * fit.eq10->standard_errors[k]) << Eq10::kNames[k];
    }
    std::printf("  R^2 = %.5f, rmse = %.4g\n", fit.eq10->r2, fit.eq10->rmse);
    EXPECT_GT(fit.eq10->r2, 0.95);
    EXPECT_NEAR(std::sqrt(fit.eq10->residual_variance), 0.01, 0.003);  // 65 degrees of freedom
  }
}

TEST(Eq10Fit, OneStandardErrorCoversTheTruthAboutTwoThirdsOfTheTime) {
  // 50 noisy data sets of the published fit: the truth should lie within
  // one reported standard error of the estimate in ~68 % of them, for every
  // parameter (the covariance scaled by s^2 = SSR / (n - p)).
  const auto started = std::chrono::steady_clock::now();
  std::array<int, 5> covered{};
  constexpr int kSeeds = 50;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const FailureCriteriaFit fit =
        fit_failure_criteria(study_peaks(kPublishedEq10, 0.01, static_cast<std::uint64_t>(seed)), FitSettings{});
    for (std::size_t k = 0; k < 5; ++k)
      covered[k] += std::abs(fit.eq10->values[k] - kPublishedEq10[k]) < fit.eq10->standard_errors[k];
  }
  int total = 0;
  for (std::size_t k = 0; k < 5; ++k) {
    const double coverage = static_cast<double>(covered[k]) / kSeeds;
    std::printf("  %-8s coverage %.2f\n", Eq10::kNames[k], coverage);
    EXPECT_GE(coverage, 0.45) << Eq10::kNames[k];
    EXPECT_LE(coverage, 0.90) << Eq10::kNames[k];
    total += covered[k];
  }
  EXPECT_NEAR(static_cast<double>(total) / (5 * kSeeds), 0.68, 0.12);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("  %d fits in %.3f s\n", kSeeds, seconds);
}

}  // namespace
}  // namespace triax::fit
