// Renumbering along the curve (dem/space_order.hpp, System's
// "Renumbering"): a renumbered state is the same physics (each particle,
// known by its id, moves as before up to rounding), a decayed order is
// renumbered at the check step and a fresh one is not, and renumbering
// keeps the bits equal on any thread count and across a restart.
#include "dem/space_order.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <random>

#include "test_systems.hpp"

namespace triax::dem {
namespace {

// An n^3 lattice of coarse spheres pressed 1 % into each other (every
// lattice neighbour overlaps), with small random velocities, between servo
// walls; numbered in a random order when `shuffled`, else along the curve.
SystemState pressed_lattice(int n, bool shuffled, double friction = 0.5) {
  const double r = testing::kCoarseRadius, spacing = 1.98 * r;
  std::mt19937_64 rng(5);
  ParticleSet lattice;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        lattice.add(Vec3(x, y, z) * spacing + Vec3::Constant(r), r * (1.0 + 0.05 * testing::uniform(rng)),
                    Fraction::coarse);
        lattice.velocity.back() =
            0.02 * Vec3(testing::uniform(rng) - 0.5, testing::uniform(rng) - 0.5, testing::uniform(rng) - 0.5);
      }
  std::vector<std::size_t> order = spatial_order(lattice, 2.2 * r, /*ties_by_position=*/true);
  if (shuffled) std::shuffle(order.begin(), order.end(), rng);
  ParticleSet ps = reordered(lattice, order);
  std::iota(ps.id.begin(), ps.id.end(), std::int64_t{0});  // ids: this (first) numbering
  Walls walls = make_box_walls(Vec3::Constant(-0.01 * r), Vec3::Constant((n - 1) * spacing + 2.06 * r));
  for (auto& c : walls.control) c = WallControl{true, 100e3, 0.5, 0.05};
  Material m;
  m.friction = friction;
  return System(ps, walls, m, Numerics{}).state();
}

std::vector<std::size_t> random_permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::mt19937_64 rng(seed);
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

std::vector<char> bytes(const SystemState& s) {
  std::vector<char> out;
  auto append = [&](const void* p, std::size_t n) {
    out.insert(out.end(), static_cast<const char*>(p), static_cast<const char*>(p) + n);
  };
  const ParticleSet& ps = s.particles;
  append(ps.position.data(), ps.size() * sizeof(Vec3));
  append(ps.velocity.data(), ps.size() * sizeof(Vec3));
  append(ps.angular_velocity.data(), ps.size() * sizeof(Vec3));
  append(ps.id.data(), ps.size() * sizeof(std::int64_t));
  append(s.walls.position.data(), sizeof(s.walls.position));
  append(s.history_pairs.data(), s.history_pairs.size() * sizeof(Pair));
  append(s.history_shear_force.data(), s.history_shear_force.size() * sizeof(Vec3));
  return out;
}

// Pressed spheres in a box nx x ny x nz lattice sites, in a random order.
ParticleSet shuffled_box(int nx, int ny, int nz, std::uint64_t seed) {
  const double r = testing::kCoarseRadius, spacing = 1.98 * r;
  ParticleSet lattice;
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) lattice.add(Vec3(x, y, z) * spacing + Vec3::Constant(r), r, Fraction::coarse);
  return reordered(lattice, random_permutation(lattice.size(), seed));
}

TEST(SpaceOrder, SlabsGoAcrossTheLongestAxisAndACutCrossesFewerPairs) {
  const double r = testing::kCoarseRadius, cell = 2.2 * r;
  // Longest along y: the slabs go across y.
  const ParticleSet box = shuffled_box(12, 30, 12, 3);
  const ParticleSet slabs = reordered(box, spatial_order(box, cell, true, ParticleOrder::slabs));
  const ParticleSet z = reordered(box, spatial_order(box, cell, true, ParticleOrder::z_curve));
  const double y0 = std::min_element(slabs.position.begin(), slabs.position.end(),
                                     [](const Vec3& a, const Vec3& b) { return a.y() < b.y(); })
                        ->y();
  for (std::size_t k = 1; k < slabs.size(); ++k)
    ASSERT_LE(std::floor((slabs.position[k - 1].y() - y0) / cell), std::floor((slabs.position[k].y() - y0) / cell))
        << "particle " << k;
  // A function of the positions alone: another shuffle, the same order.
  const ParticleSet again = shuffled_box(12, 30, 12, 4);
  EXPECT_EQ(reordered(again, spatial_order(again, cell, true, ParticleOrder::slabs)).position, slabs.position);
  // A cut through the numbering crosses fewer overlapping pairs (the gap
  // summed over the pairs is their count over every cut).
  const auto gap = [](const ParticleSet& ps) {
    return overlapping_pair_gap(ps, find_pairs_brute_force(ps.position, ps.radius, 0.0));
  };
  EXPECT_LT(gap(slabs), 0.8 * gap(z)) << gap(slabs) << " against " << gap(z);
}

TEST(SpaceOrder, ReorderingAStateAndBackGivesItsBits) {
  System s(pressed_lattice(6, /*shuffled=*/true));
  s.run(50);  // contacts with history
  const SystemState state = s.state();
  ASSERT_GT(state.history_pairs.size(), 100u);
  const std::vector<std::size_t> order = random_permutation(state.particles.size(), 3);
  std::vector<std::size_t> inverse(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inverse[order[k]] = k;
  const SystemState there = reordered(state, order);
  EXPECT_NE(bytes(there), bytes(state));
  EXPECT_EQ(bytes(reordered(there, inverse)), bytes(state));
  // Pairs stay sorted and each keeps its history, turned round where i and
  // j swap (the stored force is the one on j).
  std::map<std::pair<std::int64_t, std::int64_t>, Vec3> by_ids;
  for (std::size_t c = 0; c < state.history_pairs.size(); ++c)
    by_ids[{state.particles.id[state.history_pairs[c].i], state.particles.id[state.history_pairs[c].j]}] =
        state.history_shear_force[c];
  for (std::size_t c = 0; c < there.history_pairs.size(); ++c) {
    const Pair p = there.history_pairs[c];
    if (c > 0) {
      EXPECT_TRUE(std::tie(there.history_pairs[c - 1].i, there.history_pairs[c - 1].j) < std::tie(p.i, p.j));
    }
    const std::int64_t a = there.particles.id[p.i], b = there.particles.id[p.j];
    const Vec3 f = there.history_shear_force[c];
    if (by_ids.count({a, b})) {
      EXPECT_EQ(f, by_ids.at({a, b}));
    } else {
      EXPECT_EQ(f, -by_ids.at({b, a}));
    }
  }
}

TEST(SpaceOrder, ARenumberedStateMovesAlikeParticleByParticle) {
  // 512 particles: below the renumbering size, so each keeps its order.
  System s(pressed_lattice(8, /*shuffled=*/false));
  s.run(100);
  System original(s.state());
  System renumbered(reordered(s.state(), random_permutation(s.particles().size(), 9)));
  // 100 steps: rounding differences grow (1e-16 r after 4 steps, 2e-14 r
  // after 100 here); a few hundred steps on, one contact slides in one run
  // and sticks in the other, and the two part.
  original.run(100);
  renumbered.run(100);
  ASSERT_EQ(renumbered.renumberings(), 0u);
  // The sums go in another order, so the bits differ; the motion is the
  // same up to rounding. (Without the history turned round where pairs
  // swap, tangential forces would point the wrong way: far off.)
  const ParticleSet &a = original.particles(), &b = renumbered.particles();
  std::vector<std::size_t> where(a.size());
  for (std::size_t p = 0; p < b.size(); ++p) where[b.id[p]] = p;
  double fastest = 0.0;
  for (std::size_t p = 0; p < a.size(); ++p)
    fastest = std::max({fastest, a.velocity[p].norm(), a.angular_velocity[p].norm() * a.radius[p]});
  double position_off = 0.0, velocity_off = 0.0, moved = 0.0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    const std::size_t q = where[a.id[p]];
    position_off = std::max(position_off, (a.position[p] - b.position[q]).norm() / a.radius[p]);
    velocity_off = std::max({velocity_off, (a.velocity[p] - b.velocity[q]).norm() / fastest,
                             (a.angular_velocity[p] - b.angular_velocity[q]).norm() * a.radius[p] / fastest});
    moved = std::max(moved, (a.position[p] - s.particles().position[p]).norm() / a.radius[p]);
  }
  EXPECT_GT(moved, 1e-4);  // the particles did move
  EXPECT_LT(position_off, 1e-12) << "moved " << moved;
  EXPECT_LT(velocity_off, 1e-9);
  EXPECT_GT(original.state().history_pairs.size(), 500u);
}

TEST(SpaceOrder, OverlappingPairGapMatchesBruteForce) {
  System s(pressed_lattice(6, /*shuffled=*/true));
  s.run(20);
  const ParticleSet& ps = s.particles();
  const std::vector<std::size_t> order = random_permutation(ps.size(), 4);
  std::vector<std::size_t> renamed(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) renamed[order[k]] = k;
  double gap = 0.0, renamed_gap = 0.0;
  int overlapping = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j)
      if ((ps.position[j] - ps.position[i]).norm() < ps.radius[i] + ps.radius[j]) {
        gap += static_cast<double>(j - i);
        renamed_gap += std::abs(static_cast<double>(renamed[j]) - static_cast<double>(renamed[i]));
        ++overlapping;
      }
  ASSERT_GT(overlapping, 300);
  EXPECT_EQ(overlapping_pair_gap(ps, s.contacts().pairs()), gap);
  EXPECT_EQ(overlapping_pair_gap(ps, s.contacts().pairs(), order), renamed_gap);
}

// 4913 particles: renumbered when decayed.
constexpr int kSide = 17;
static_assert(kSide * kSide * kSide >= static_cast<int>(kRenumberMinimumParticles));

TEST(Renumbering, ADecayedOrderIsRenumberedAtTheCheckStepAndAFreshOneIsNot) {
  System decayed(pressed_lattice(kSide, /*shuffled=*/true));
  System fresh(pressed_lattice(kSide, /*shuffled=*/false));
  decayed.run(kRenumberCheckSteps);
  fresh.run(kRenumberCheckSteps);
  EXPECT_EQ(decayed.renumberings(), 0u);
  const SystemState before = decayed.state();
  const double gap_before = overlapping_pair_gap(decayed.particles(), decayed.contacts().pairs());
  decayed.step();
  fresh.step();
  EXPECT_EQ(decayed.renumberings(), 1u);
  EXPECT_EQ(fresh.renumberings(), 0u);
  // Along the curve now: the overlapping pairs' index gap fell many times
  // over, and every particle kept its id (a permutation of the old ones).
  const double gap_after = overlapping_pair_gap(decayed.particles(), decayed.contacts().pairs());
  EXPECT_LT(gap_after * 10, gap_before);
  std::vector<std::int64_t> ids = decayed.particles().id;
  std::sort(ids.begin(), ids.end());
  for (std::size_t p = 0; p < ids.size(); ++p) ASSERT_EQ(ids[p], static_cast<std::int64_t>(p));
  std::map<std::int64_t, double> radius_of;
  for (std::size_t p = 0; p < before.particles.size(); ++p) radius_of[before.particles.id[p]] = before.particles.radius[p];
  for (std::size_t p = 0; p < ids.size(); ++p)
    ASSERT_EQ(decayed.particles().radius[p], radius_of.at(decayed.particles().id[p]));
  decayed.run(kRenumberCheckSteps);
  EXPECT_EQ(decayed.renumberings(), 1u);  // fresh after it: left alone
}

std::vector<char> run_bytes(int threads, std::uint64_t steps) {
  omp_set_num_threads(threads);
  System s(pressed_lattice(kSide, /*shuffled=*/true));
  s.run(steps);
  omp_set_num_threads(1);
  EXPECT_EQ(s.renumberings(), 1u);
  return bytes(s.state());
}

TEST(Renumbering, OneAndTwoThreadsAndARestartGiveTheSameBits) {
  const std::uint64_t steps = kRenumberCheckSteps + 300;
  const std::vector<char> one = run_bytes(1, steps);
  EXPECT_EQ(one, run_bytes(2, steps));
  // Restarts before and after the renumbering step, and on it.
  for (const std::uint64_t at : {kRenumberCheckSteps - 200, kRenumberCheckSteps, kRenumberCheckSteps + 100}) {
    System first(pressed_lattice(kSide, /*shuffled=*/true));
    first.run(at);
    System resumed(first.state());
    resumed.run(steps - at);
    EXPECT_EQ(bytes(resumed.state()), one) << "restarted at step " << at;
  }
}

TEST(Renumbering, ASystemRenumbersAlongItsOwnOrder) {
  SystemState state = pressed_lattice(kSide, /*shuffled=*/true);
  state.numerics.particle_order = ParticleOrder::slabs;
  System s(state);
  s.run(kRenumberCheckSteps + 1);
  ASSERT_EQ(s.renumberings(), 1u);
  // Numbered along the slabs: that order of its particles is the identity.
  const std::vector<double>& radius = s.particles().radius;
  const double r_max = *std::max_element(radius.begin(), radius.end());
  const std::vector<std::size_t> order = spatial_order(s.particles(), 2 * r_max, true, ParticleOrder::slabs);
  std::vector<std::size_t> identity(order.size());
  std::iota(identity.begin(), identity.end(), std::size_t{0});
  EXPECT_EQ(order, identity);
}

}  // namespace
}  // namespace triax::dem
