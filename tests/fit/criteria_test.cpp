// The corrected Eqs. 9 and 10 (PHYSICS.md, Failure criteria) against the
// study's own numbers, and the two written as one another.
#include <gtest/gtest.h>

#include <array>

#include "fit/criteria.hpp"
#include "synthetic_peaks.hpp"

namespace triax::fit {
namespace {

using testing::kPublishedEq10;

TEST(Criteria, PublishedEq10GivesTheStudysPeakRatios) {
  // PHYSICS.md: the published fit gives 1.40 at f_c = 25 %, 200 kPa, and
  // 1.15 and 1.33 at f_c = 20 %, 20 and 200 kPa (two decimals).
  EXPECT_NEAR(Eq10::stress_ratio(kPublishedEq10.data(), 0.25, 200.0), 1.40, 0.005);
  EXPECT_NEAR(Eq10::stress_ratio(kPublishedEq10.data(), 0.20, 20.0), 1.15, 0.005);
  EXPECT_NEAR(Eq10::stress_ratio(kPublishedEq10.data(), 0.20, 200.0), 1.33, 0.005);
}

TEST(Criteria, Eq10AtOneFinesContentIsEq9) {
  // Eq. 10 at fixed f_c is Eq. 9 with A1 = A, p1 = a_f f_c + b_f, eta0 = c_f f_c + eta_f.
  const double f = 0.15;
  const std::array<double, 3> eq9 = {kPublishedEq10[0], kPublishedEq10[1] * f + kPublishedEq10[2],
                                     kPublishedEq10[3] * f + kPublishedEq10[4]};
  for (double s : testing::kStudyPressuresKpa)
    EXPECT_DOUBLE_EQ(Eq9::stress_ratio(eq9.data(), f, s), Eq10::stress_ratio(kPublishedEq10.data(), f, s)) << s;
}

TEST(Criteria, LimitsOfEq9) {
  // sigma_c -> 0: A1 + eta0; sigma_c >> p1: eta0.
  const std::array<double, 3> q = {-0.3, 100.0, 1.4};
  EXPECT_DOUBLE_EQ(Eq9::stress_ratio(q.data(), 0.0, 0.0), 1.1);
  EXPECT_NEAR(Eq9::stress_ratio(q.data(), 0.0, 1e5), 1.4, 1e-15);
}

}  // namespace
}  // namespace triax::fit
