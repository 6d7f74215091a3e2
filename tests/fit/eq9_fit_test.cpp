// Eq. 9 per fines content: the scan's starting value, recovery of known
// parameters from noise-free and noisy peaks, and the coverage of the
// reported standard errors.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "fit/criteria.hpp"
#include "fit/failure_criteria.hpp"
#include "fit/starting_values.hpp"
#include "synthetic_peaks.hpp"

namespace triax::fit {
namespace {

using testing::kStudyPressuresKpa;
using testing::synthetic_peaks;

// Plausible Eq. 9 sets, p1 from 50 to 250 kPa, rising and falling peaks.
const std::vector<std::array<double, 3>> kSets = {
    {-0.30, 50.0, 1.20}, {-0.25, 120.0, 1.30}, {-0.35, 250.0, 1.45}, {0.20, 80.0, 1.10}};

LeastSquaresFit fit_one(const std::array<double, 3>& q, double sigma, std::uint64_t seed) {
  const FailureCriteriaFit fit =
      fit_failure_criteria(synthetic_peaks<Eq9>(q, {0.1}, kStudyPressuresKpa, sigma, seed), FitSettings{});
  EXPECT_EQ(fit.eq9.size(), 1u);
  EXPECT_FALSE(fit.eq10);  // one fines content: Eq. 10 skipped, not refused
  return fit.eq9.at(0).fit;
}

TEST(Eq9Fit, ScanStartsWithinOneGridStepOfTheTrueP1) {
  // 50 points per decade: neighbours differ by a factor 10^(1/50) = 1.047.
  for (const auto& q : kSets) {
    const Eq9Start start = eq9_start(synthetic_peaks<Eq9>(q, {0.1}, kStudyPressuresKpa));
    EXPECT_FALSE(start.at_edge);
    EXPECT_NEAR(start.parameters[Eq9::p1_kpa] / q[Eq9::p1_kpa], 1.0, 0.047) << q[1];
    EXPECT_DOUBLE_EQ(start.scan.lo_kpa, 1.0);
    EXPECT_DOUBLE_EQ(start.scan.hi_kpa, 1e4);
  }
}

TEST(Eq9Fit, NoiseFreePeaksGiveTheParametersBack) {
  for (const auto& q : kSets) {
    const LeastSquaresFit fit = fit_one(q, 0.0, 1);
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(fit.values[k] / q[k], 1.0, 1e-6) << Eq9::kNames[k];
    EXPECT_NEAR(fit.r2, 1.0, 1e-12);
    EXPECT_EQ(fit.points, 10u);
  }
}

TEST(Eq9Fit, NoisyPeaksGiveTheParametersWithinThreeStandardErrors) {
  for (const auto& q : kSets) {
    const LeastSquaresFit fit = fit_one(q, 0.01, 42);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_GT(fit.standard_errors[k], 0.0);
      EXPECT_LT(std::abs(fit.values[k] - q[k]), 3.0 * fit.standard_errors[k]) << Eq9::kNames[k] << " of p1 = " << q[1];
    }
    // The residual spread estimates the noise: s within a factor 2 of 0.01 (7 degrees of freedom).
    EXPECT_GT(std::sqrt(fit.residual_variance), 0.005);
    EXPECT_LT(std::sqrt(fit.residual_variance), 0.02);
  }
}

TEST(Eq9Fit, OneStandardErrorCoversTheTruthAboutTwoThirdsOfTheTime) {
  // Gaussian errors: |estimate - truth| < stderr with probability 68 %
  // when the covariance is scaled right (s^2 (J^T J)^-1).
  int covered = 0, trials = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed)
    for (const auto& q : kSets) {
      const LeastSquaresFit fit = fit_one(q, 0.01, seed);
      for (std::size_t k = 0; k < 3; ++k) {
        covered += std::abs(fit.values[k] - q[k]) < fit.standard_errors[k];
        ++trials;
      }
    }
  // With s estimated from 7 degrees of freedom the 1-stderr band is a
  // Student-t one: P(|t_7| < 1) = 0.65. 600 trials: +-0.02 (1 sigma).
  const double coverage = static_cast<double>(covered) / trials;
  std::printf("  Eq. 9 coverage %.3f of %d\n", coverage, trials);
  EXPECT_GT(coverage, 0.57);
  EXPECT_LT(coverage, 0.73);
}

}  // namespace
}  // namespace triax::fit
