// The size-aware grid finds exactly the pairs brute force finds.
#include <gtest/gtest.h>
#include <omp.h>

#include <random>

#include "dem/neighbour_search.hpp"
#include "test_systems.hpp"

namespace triax::dem {
namespace {

using testing::uniform;

struct Cloud {
  std::vector<Vec3> x;
  std::vector<double> r;
};

// Random bidisperse spheres in a unit-ish box (overlaps allowed), plus
// planted pairs whose gap is the skin just below and just above.
Cloud random_cloud(int count, double size_ratio, double fine_share, double skin, unsigned seed) {
  std::mt19937_64 rng(seed);
  Cloud c;
  const double rc = 0.02, rf = rc / size_ratio;
  for (int k = 0; k < count; ++k) {
    c.x.emplace_back(uniform(rng), uniform(rng), uniform(rng));
    c.r.push_back(uniform(rng) < fine_share ? rf : rc);
  }
  for (int k = 0; k < 50; ++k) {
    const Vec3 a(0.1 + 0.8 * uniform(rng), 0.1 + 0.8 * uniform(rng), 0.1 + 0.8 * uniform(rng));
    const Vec3 dir = Vec3(uniform(rng) - 0.5, uniform(rng) - 0.5, uniform(rng) - 0.5).normalized();
    const double ra = k % 2 ? rc : rf, rb = k % 3 ? rf : rc;
    const double gap = skin * (k % 4 < 2 ? 1 - 1e-9 : 1 + 1e-9);
    c.x.push_back(a);
    c.r.push_back(ra);
    c.x.push_back(a + (ra + rb + gap) * dir);
    c.r.push_back(rb);
  }
  return c;
}

void expect_same_as_brute_force(const Cloud& c, double skin) {
  const auto reference = find_pairs_brute_force(c.x, c.r, skin);
  ASSERT_GT(reference.size(), 100u);
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const auto found = find_pairs(c.x, c.r, Vec3::Zero(), Vec3::Ones(), skin);
    EXPECT_EQ(found, reference) << threads << " threads";
  }
  omp_set_num_threads(1);
}

TEST(NeighbourSearch, MatchesBruteForceAtSizeRatio4) {
  const double skin = 0.2 * 0.005;
  expect_same_as_brute_force(random_cloud(6000, 4.0, 0.94, skin, 1), skin);
}

TEST(NeighbourSearch, MatchesBruteForceAtSizeRatio1) {
  const double skin = 0.2 * 0.02;
  expect_same_as_brute_force(random_cloud(3000, 1.0, 0.5, skin, 2), skin);
}

TEST(NeighbourSearch, OneSearchReusedFindsWhatAFreshOneFinds) {
  // What a System does at each rebuild: the same search object, its output
  // vector handed back; here across clouds that need two grids, one grid,
  // more and fewer particles and pairs, and 1 to 3 threads.
  const double skin = 0.001;
  NeighbourSearch search;
  std::vector<Pair> out;
  unsigned seed = 20;
  for (const auto& [count, ratio] : {std::pair{6000, 4.0}, {1500, 1.0}, {3000, 4.0}, {200, 4.0}, {4000, 1.0}}) {
    const Cloud c = random_cloud(count, ratio, 0.9, skin, ++seed);
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      search.find(c.x, c.r, Vec3::Zero(), Vec3::Ones(), skin, out);
      EXPECT_EQ(out, find_pairs_brute_force(c.x, c.r, skin)) << count << " particles, " << threads << " threads";
    }
  }
  omp_set_num_threads(1);
  // A copy holds no buffers of its own yet and searches as well.
  NeighbourSearch copy = search;
  const Cloud c = random_cloud(2500, 4.0, 0.9, skin, 99);
  copy.find(c.x, c.r, Vec3::Zero(), Vec3::Ones(), skin, out);
  EXPECT_EQ(out, find_pairs_brute_force(c.x, c.r, skin));
}

TEST(NeighbourSearch, FindsParticlesOutsideTheGridBox) {
  // Particles overlapping a wall sit outside [lo, hi]: clamped, not lost.
  Cloud c = random_cloud(2000, 4.0, 0.9, 0.001, 3);
  for (auto& x : c.x) x = 1.2 * x - Vec3::Constant(0.1);
  const auto reference = find_pairs_brute_force(c.x, c.r, 0.001);
  EXPECT_EQ(find_pairs(c.x, c.r, Vec3::Zero(), Vec3::Ones(), 0.001), reference);
}

TEST(NeighbourSearch, ForcedCoarseGridGivesTheSamePairs) {
  const double skin = 0.001;
  // Squeezed into a 0.3 box: solid fraction about 0.35, as in a packing.
  Cloud c = random_cloud(4000, 4.0, 0.94, skin, 4);
  for (auto& x : c.x) x *= 0.3;
  const Vec3 hi = Vec3::Constant(0.3);
  NeighbourSearchStats fine, coarse;
  const auto a = find_pairs(c.x, c.r, Vec3::Zero(), hi, skin, 0.0, &fine);
  const auto b = find_pairs(c.x, c.r, Vec3::Zero(), hi, skin, 2 * 0.02 + skin, &coarse);
  EXPECT_EQ(a, find_pairs_brute_force(c.x, c.r, skin));
  EXPECT_EQ(a, b);
  // The point of the two size classes: far fewer distance tests than one
  // grid sized for the coarse particles (measured: about 7x at R = 4).
  EXPECT_TRUE(fine.two_grids);
  EXPECT_FALSE(coarse.two_grids);
  EXPECT_LT(3 * fine.distance_tests, coarse.distance_tests);
}

TEST(NeighbourSearch, MatchesBruteForceForAContinuousSpreadOfSizes) {
  // Radii spread uniformly over [r, 4 r]: the size classes split in the
  // middle of a continuum, and pairs straddling the split must all be found.
  const double skin = 0.001;
  Cloud c = random_cloud(3000, 4.0, 0.5, skin, 5);
  std::mt19937_64 rng(6);
  for (double& r : c.r) r = 0.005 * (1 + 3 * uniform(rng));
  expect_same_as_brute_force(c, skin);
}

}  // namespace
}  // namespace triax::dem
