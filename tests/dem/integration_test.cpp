// The flat-array update (dem/integration): each component as the scalar
// law PHYSICS.md gives, and the fused speed the same as a separate pass,
// bit for bit, on ranges that do and do not fill whole blocks.
#include "dem/integration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace triax::dem {
namespace {

struct Arrays {
  std::vector<double> v, x, f, scale;
};

Arrays random_arrays(std::int64_t particles, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Arrays a;
  for (std::int64_t e = 0; e < 3 * particles; ++e) {
    a.v.push_back(e % 7 == 0 ? 0.0 : u(rng));  // some at rest: sign 0
    a.x.push_back(u(rng));
    a.f.push_back(u(rng));
    a.scale.push_back(1.0 + u(rng) * 0.5);
  }
  return a;
}

TEST(Integration, TheFusedSpeedIsTheSeparatePassOnAnyRange) {
  const double alpha = 0.7, dt = 1e-3;
  const std::int64_t n = 1000;
  for (const auto& [first, last] : {std::pair<std::int64_t, std::int64_t>{0, n}, {0, 128}, {0, 129}, {5, 5},
                                   {7, 300}, {127, 513}, {999, 1000}}) {
    Arrays fused = random_arrays(n, 3);
    Arrays plain = fused;
    const double fastest = damped_update_fastest(fused.v.data(), fused.x.data(), fused.f.data(),
                                                 fused.scale.data(), alpha, dt, first, last);
    // The law component by component, then the speeds in a separate pass.
    double expected = 0.0;
    for (std::int64_t e = 3 * first; e < 3 * last; ++e) {
      const double sign = plain.v[e] > 0.0 ? 1.0 : (plain.v[e] < 0.0 ? -1.0 : 0.0);
      plain.v[e] = plain.v[e] + (plain.f[e] - alpha * std::abs(plain.f[e]) * sign) * plain.scale[e];
      plain.x[e] += plain.v[e] * dt;
    }
    for (std::int64_t p = first; p < last; ++p) {
      const double* w = plain.v.data() + 3 * p;
      expected = std::max(expected, w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    }
    EXPECT_EQ(fastest, expected) << first << " to " << last;
    EXPECT_EQ(fused.v, plain.v) << first << " to " << last;
    EXPECT_EQ(fused.x, plain.x) << first << " to " << last;
  }
}

TEST(Integration, WithoutPositionsOnlyTheVelocitiesMove) {
  Arrays a = random_arrays(200, 5);
  const Arrays before = a;
  damped_update(a.v.data(), nullptr, a.f.data(), a.scale.data(), 0.7, 1e-3, 30, 301);
  EXPECT_EQ(a.x, before.x);
  for (std::size_t e = 0; e < a.v.size(); ++e) {
    if (e < 30 || e >= 301) {
      EXPECT_EQ(a.v[e], before.v[e]) << e;
    } else {
      EXPECT_NE(a.v[e], before.v[e]) << e;
    }
  }
}

}  // namespace
}  // namespace triax::dem
