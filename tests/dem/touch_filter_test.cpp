// The pair loop's vector pre-test (dem/touch_filter.hpp) against the
// loop's own scalar test, pair by pair: it must let through every pair that
// overlaps or holds history, and it should drop those clearly apart.
#include "dem/touch_filter.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "test_systems.hpp"

namespace triax::dem {
namespace {

TEST(TouchFilter, LetsThroughEveryOverlappingOrHeldPairAndDropsTheRestOnAnyCount) {
  const TouchFilter filter = touch_filter();
  if (filter == nullptr) GTEST_SKIP() << "no AVX-512 here: the loop tests every pair itself";
  std::mt19937_64 rng(17);
  const double r0 = testing::kCoarseRadius;
  std::vector<Vec3> x(1000);
  std::vector<double> r(1000);
  for (std::size_t p = 0; p < x.size(); ++p) {
    x[p] = Vec3(testing::uniform(rng), testing::uniform(rng), testing::uniform(rng)) * 6 * r0;
    r[p] = r0 * (0.25 + 0.75 * testing::uniform(rng));
  }
  // Pairs at every distance, some exactly touching (dist^2 == rsum^2 is
  // apart for the loop), some with history though apart.
  std::vector<Pair> pairs;
  std::vector<Touching> held;
  for (int k = 0; k < 20000; ++k) {
    const auto i = static_cast<std::int32_t>(rng() % 999);
    const auto j = static_cast<std::int32_t>(i + 1 + rng() % (999 - i));
    pairs.push_back({i, j});
    held.push_back(rng() % 7 == 0 ? Touching::yes : Touching::no);
  }
  x[1] = x[0] + Vec3(r[0] + r[1], 0, 0);  // touching exactly at one point
  pairs[5] = {0, 1};
  std::vector<PackedSphere> spheres(x.size());
  for (std::size_t p = 0; p < x.size(); ++p) spheres[p] = {x[p].x(), x[p].y(), x[p].z(), r[p]};
  int through = 0, dropped = 0;
  for (const int count : {1, 7, 8, 9, 63, 64}) {
    for (std::size_t k = 0; k + count <= pairs.size(); k += count) {
      const std::uint64_t mask = filter(pairs.data() + k, spheres.data(), held.data() + k, count);
      if (count < 64) {
        EXPECT_EQ(mask >> count, 0u) << "bits beyond the count";
      }
      for (int b = 0; b < count; ++b) {
        const Pair p = pairs[k + b];
        const double rsum = r[p.i] + r[p.j];
        const bool overlaps = !((x[p.j] - x[p.i]).squaredNorm() >= rsum * rsum);
        const bool let = (mask >> b) & 1u;
        if (overlaps || held[k + b] == Touching::yes) {
          ASSERT_TRUE(let) << "pair " << k + b << " (" << p.i << ", " << p.j << ") was dropped";
        }
        // Clearly apart (by more than the filter's margin) and no history: dropped.
        if (!overlaps && held[k + b] == Touching::no &&
            (x[p.j] - x[p.i]).squaredNorm() > rsum * rsum * (1 + 1e-5)) {
          EXPECT_FALSE(let) << "pair " << k + b;
        }
        through += let;
        dropped += !let;
      }
    }
  }
  EXPECT_GT(through, 1000);
  EXPECT_GT(dropped, 10000);
}

}  // namespace
}  // namespace triax::dem
