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

TEST(DegenerateData, NoPeaksAtAll) {
  EXPECT_TRUE(contains(error_of([] { fit_failure_criteria({}, FitSettings{}); }), "no peaks to fit"));
}

}  // namespace
}  // namespace triax::fit
