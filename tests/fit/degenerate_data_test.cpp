// Data that cannot determine a criterion get an InputError saying what is
// missing, never an abort (Ceres aborts on misuse) or a silent nonsense fit.
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "../io/test_support.hpp"
#include "fit/criteria.hpp"
#include "fit/failure_criteria.hpp"
#include "fit/least_squares.hpp"
#include "synthetic_peaks.hpp"

namespace triax::fit {
namespace {

using io::testing::error_of;
using testing::kPublishedEq10;
using testing::synthetic_peaks;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(DegenerateData, ThreePressuresAreTooFewForEq9AndTheMessageSaysWhere) {
  std::vector<Peak> peaks = testing::study_peaks(kPublishedEq10);
  // Keep 10, 50 and 100 kPa at f_c = 0.1 only.
  std::erase_if(peaks, [](const Peak& p) {
    return p.fines_content == 0.1 && p.confining_pressure_kpa != 10 && p.confining_pressure_kpa != 50 &&
           p.confining_pressure_kpa != 100;
  });
  const std::string message = error_of([&] { fit_failure_criteria(peaks, FitSettings{}); });
  EXPECT_TRUE(contains(message, "Eq. 9 at f_c = 0.1 ")) << message;
  EXPECT_TRUE(contains(message, "3 distinct confining pressures (10, 50, 100 kPa)")) << message;
  EXPECT_TRUE(contains(message, "needs at least 4 per fines content")) << message;
}

TEST(DegenerateData, RepeatedPressuresDoNotCountTwice) {
  std::vector<Peak> peaks = synthetic_peaks<Eq9>({-0.3, 100, 1.3}, {0.1}, {10, 10, 50, 50, 100, 100});
  const std::string message = error_of([&] { fit_failure_criteria(peaks, FitSettings{}); });
  EXPECT_TRUE(contains(message, "3 distinct confining pressures")) << message;
}

TEST(DegenerateData, OneFinesContentSkipsEq10UnlessItIsRequired) {
  const std::vector<Peak> peaks = synthetic_peaks<Eq10>(kPublishedEq10, {0.2}, testing::kStudyPressuresKpa);
  const FailureCriteriaFit fit = fit_failure_criteria(peaks, FitSettings{});
  EXPECT_FALSE(fit.eq10);
  EXPECT_FALSE(fit.trends);
  ASSERT_EQ(fit.eq9.size(), 1u);
  EXPECT_TRUE(contains(fit.eq10_skipped, "Eq. 10 needs peaks at 2 or more fines contents")) << fit.eq10_skipped;

  FitSettings required;
  required.require_eq10 = true;
  const std::string message = error_of([&] { fit_failure_criteria(peaks, required); });
  EXPECT_TRUE(contains(message, "all 10 peaks are at f_c = 0.2")) << message;
  EXPECT_TRUE(contains(message, "fit.require_eq10 is true")) << message;
}

TEST(DegenerateData, NearbyFinesContentsAreOneWithinTheTolerance) {
  // 0.2 and 0.205 are one f_c at the default tolerance 0.01, two at 0.001.
  std::vector<Peak> peaks = synthetic_peaks<Eq10>(kPublishedEq10, {0.2, 0.205}, testing::kStudyPressuresKpa);
  EXPECT_FALSE(fit_failure_criteria(peaks, FitSettings{}).eq10);
  EXPECT_TRUE(fit_failure_criteria(peaks, FitSettings{0.001, true}).eq10);
}

TEST(DegenerateData, FlatOrStraightPeaksDoNotDetermineP1) {
  const std::vector<double> pressures = testing::kStudyPressuresKpa;
  const std::vector<Peak> flat = synthetic_peaks<Eq9>({0.0, 100, 1.3}, {0.1}, pressures);
  const std::string message = error_of([&] { fit_failure_criteria(flat, FitSettings{}); });
  EXPECT_TRUE(contains(message, "the peaks do not determine p1 and A1: the peak stress ratio is 1.3 at every pressure"))
      << message;
  // A straight line in sigma_c: the decay would have to be infinite.
  std::vector<Peak> straight = flat;
  for (Peak& p : straight) p.peak_stress_ratio = 1.1 + 1e-4 * p.confining_pressure_kpa;
  const std::string upper = error_of([&] { fit_failure_criteria(straight, FitSettings{}); });
  EXPECT_TRUE(contains(upper, "the best p1 of a scan over [1, 10000] kPa is at its upper end")) << upper;
  // A step at the lowest pressure: the decay would have to be below the scan.
  std::vector<Peak> step = flat;
  step.front().peak_stress_ratio = 1.0;
  const std::string lower = error_of([&] { fit_failure_criteria(step, FitSettings{}); });
  EXPECT_TRUE(contains(lower, "is at its lower end")) << lower;
}

TEST(DegenerateData, SingularCovarianceIsAnInputError) {
  // With A1 = 0 the peaks say nothing about p1: its Jacobian column is zero.
  const std::vector<Peak> flat = synthetic_peaks<Eq9>({0.0, 100, 1.3}, {0.1}, testing::kStudyPressuresKpa);
  const std::string message = error_of([&] { least_squares_eq9(flat, {{0.0, 100.0, 1.3}}, "Eq. 9 test"); });
  EXPECT_TRUE(contains(message, "Eq. 9 test: the data do not determine the parameters")) << message;
}

TEST(DegenerateData, StartsOutsideTheDomainAreNeverHandedToCeres) {
  // p1 <= 0 is outside Eq. 9's domain: such a start is skipped (Ceres would
  // fail its first evaluation), and with no other start the fit fails by name.
  const std::vector<Peak> peaks = synthetic_peaks<Eq9>({-0.3, 100, 1.3}, {0.1}, testing::kStudyPressuresKpa);
  try {
    least_squares_eq9(peaks, {{-0.3, -100.0, 1.3}}, "Eq. 9 test");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "Eq. 9 test: the least-squares solve failed: no usable starting value")) << e.what();
  }
  // A bad start beside a good one: the good one's solution.
  const LeastSquaresFit fit = least_squares_eq9(peaks, {{-0.3, -100.0, 1.3}, {-0.2, 150.0, 1.2}}, "Eq. 9 test");
  EXPECT_EQ(fit.start, 1u);
  EXPECT_NEAR(fit.values[Eq9::p1_kpa], 100.0, 1e-6);
}

// fit.undetermined = skip: the study's grid with f_c = 0.1 made undetermined
// (3 pressures, or flat peaks); the other six groups are good Eq. 9 data.
std::vector<Peak> with_three_pressures_at_0_1() {
  std::vector<Peak> peaks = testing::study_peaks(kPublishedEq10);
  std::erase_if(peaks, [](const Peak& p) {
    return p.fines_content == 0.1 && p.confining_pressure_kpa != 10 && p.confining_pressure_kpa != 50 &&
           p.confining_pressure_kpa != 100;
  });
  return peaks;
}

FitSettings skipping() {
  FitSettings s;
  s.undetermined = Undetermined::skip;
  return s;
}

void expect_same_eq9(const std::vector<Eq9Fit>& a, const std::vector<Eq9Fit>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t g = 0; g < a.size(); ++g) {
    EXPECT_EQ(a[g].group.fines_content, b[g].group.fines_content) << g;
    EXPECT_EQ(a[g].group.members.size(), b[g].group.members.size()) << g;
    EXPECT_EQ(a[g].fit.values, b[g].fit.values) << g;
    EXPECT_EQ(a[g].fit.standard_errors, b[g].fit.standard_errors) << g;
    EXPECT_EQ(a[g].fit.residuals, b[g].fit.residuals) << g;
  }
}

TEST(UndeterminedSkip, AGroupWithThreePressuresIsListedAndTheOthersAreFittedAsWithoutIt) {
  const std::vector<Peak> peaks = with_three_pressures_at_0_1();
  const std::string refused = error_of([&] { fit_failure_criteria(peaks, FitSettings{}); });
  ASSERT_TRUE(contains(refused, "3 distinct confining pressures (10, 50, 100 kPa)")) << refused;

  const FailureCriteriaFit fit = fit_failure_criteria(peaks, skipping());
  ASSERT_EQ(fit.eq9_undetermined.size(), 1u);
  EXPECT_NEAR(fit.eq9_undetermined[0].group.fines_content, 0.1, 1e-15);
  EXPECT_EQ(fit.eq9_undetermined[0].group.members.size(), 3u);
  EXPECT_EQ(fit.eq9_undetermined[0].reason, refused);  // the very message of the default mode

  // Eq. 9 and the trends: those of the data without f_c = 0.1.
  std::vector<Peak> without = peaks;
  std::erase_if(without, [](const Peak& p) { return p.fines_content == 0.1; });
  const FailureCriteriaFit reference = fit_failure_criteria(without, FitSettings{});
  expect_same_eq9(fit.eq9, reference.eq9);
  ASSERT_TRUE(fit.trends);
  EXPECT_EQ(fit.trends->p1_slope_kpa, reference.trends->p1_slope_kpa);
  EXPECT_EQ(fit.trends->eta0_slope, reference.trends->eta0_slope);
  // Eq. 10 over all peaks, those at f_c = 0.1 included (noise-free: the truth).
  ASSERT_TRUE(fit.eq10) << fit.eq10_skipped;
  EXPECT_EQ(fit.eq10->points, 63u);
  for (std::size_t k = 0; k < 5; ++k)
    EXPECT_NEAR(fit.eq10->values[k] / kPublishedEq10[k], 1.0, 1e-6) << Eq10::kNames[k];
}

TEST(UndeterminedSkip, FlatPeaksAtOneFinesContentAreListedWithTheirReason) {
  std::vector<Peak> peaks = testing::study_peaks(kPublishedEq10, 0.01, 7);
  for (Peak& p : peaks)
    if (p.fines_content == 0.1) p.peak_stress_ratio = 1.3;
  const std::string refused = error_of([&] { fit_failure_criteria(peaks, FitSettings{}); });
  ASSERT_TRUE(contains(refused, "Eq. 9 at f_c = 0.1 ")) << refused;
  ASSERT_TRUE(contains(refused, "the peak stress ratio is 1.3 at every pressure")) << refused;

  const FailureCriteriaFit fit = fit_failure_criteria(peaks, skipping());
  ASSERT_EQ(fit.eq9_undetermined.size(), 1u);
  EXPECT_EQ(fit.eq9_undetermined[0].reason, refused);
  EXPECT_EQ(fit.eq9_undetermined[0].group.members.size(), 10u);
  std::vector<Peak> without = peaks;
  std::erase_if(without, [](const Peak& p) { return p.fines_content == 0.1; });
  expect_same_eq9(fit.eq9, fit_failure_criteria(without, FitSettings{}).eq9);
  ASSERT_TRUE(fit.eq10) << fit.eq10_skipped;
  EXPECT_EQ(fit.eq10->points, 70u);
  EXPECT_EQ(fit.eq10->residuals.size(), 70u);
}

TEST(UndeterminedSkip, NothingDeterminedIsStillAResultWithEverythingListed) {
  // Flat peaks at two fines contents: no Eq. 9, and Eq. 10's covariance is singular.
  const std::vector<Peak> flat = synthetic_peaks<Eq9>({0.0, 100, 1.3}, {0.1, 0.2}, testing::kStudyPressuresKpa);
  EXPECT_TRUE(contains(error_of([&] { fit_failure_criteria(flat, FitSettings{}); }), "Eq. 9 at f_c = 0.1 "));
  const FailureCriteriaFit fit = fit_failure_criteria(flat, skipping());
  EXPECT_TRUE(fit.eq9.empty());
  ASSERT_EQ(fit.eq9_undetermined.size(), 2u);
  EXPECT_NEAR(fit.eq9_undetermined[0].group.fines_content, 0.1, 1e-15);
  EXPECT_NEAR(fit.eq9_undetermined[1].group.fines_content, 0.2, 1e-15);
  for (const Eq9Undetermined& u : fit.eq9_undetermined)
    EXPECT_TRUE(contains(u.reason, "the peaks do not determine p1 and A1")) << u.reason;
  EXPECT_FALSE(fit.trends);
  EXPECT_FALSE(fit.eq10);
  EXPECT_TRUE(contains(fit.eq10_skipped, "Eq. 10 (20 peaks): the data do not determine")) << fit.eq10_skipped;
  // fit.require_eq10 still makes an Eq. 10 that cannot be fitted an error.
  FitSettings required = skipping();
  required.require_eq10 = true;
  EXPECT_TRUE(contains(error_of([&] { fit_failure_criteria(flat, required); }), "Eq. 10 (20 peaks): the data do not determine"));

  // Too few peaks for Eq. 10 (5), and a single fines content: skipped as today.
  const std::vector<Peak> five = synthetic_peaks<Eq10>(kPublishedEq10, {0.1}, {10, 100, 1000});
  std::vector<Peak> two_fines = five;
  for (Peak p : synthetic_peaks<Eq10>(kPublishedEq10, {0.2}, {10, 100})) two_fines.push_back(p);
  const FailureCriteriaFit small = fit_failure_criteria(two_fines, skipping());
  EXPECT_TRUE(small.eq9.empty());
  EXPECT_EQ(small.eq9_undetermined.size(), 2u);
  EXPECT_TRUE(contains(small.eq10_skipped, "Eq. 10 needs more than 5 peaks, got 5")) << small.eq10_skipped;
  const FailureCriteriaFit single = fit_failure_criteria(five, skipping());
  EXPECT_EQ(single.eq9_undetermined.size(), 1u);
  EXPECT_TRUE(contains(single.eq10_skipped, "Eq. 10 needs peaks at 2 or more fines contents")) << single.eq10_skipped;
}

TEST(DegenerateData, NoPeaksAtAll) {
  EXPECT_TRUE(contains(error_of([] { fit_failure_criteria({}, FitSettings{}); }), "no peaks to fit"));
}

}  // namespace
}  // namespace triax::fit
