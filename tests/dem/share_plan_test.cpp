// The cut of a step between threads: shares of work in proportion to the
// threads' speeds, and the boundary pairs (j in a later share than i)
// listed once each, with every share's incoming ones in the order its
// particles sum them (particle, then partner ascending), and the particles
// those pairs read (the ghosts).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "dem/share_plan.hpp"
#include "test_systems.hpp"

namespace triax::dem {
namespace {

// Random candidate pairs among `n` particles, each within `reach` of i in
// index (as a space-ordered numbering gives).
ContactList random_contacts(int n, int reach, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Pair> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < std::min(n, i + reach); ++j)
      if (testing::uniform(rng) < 0.3) pairs.push_back({i, j});
  ContactList c;
  c.rebuild(pairs, static_cast<std::size_t>(n));
  return c;
}

int share_of(const SharePlan& plan, std::int64_t p) {
  int s = 0;
  while (p >= plan.first_particle[s + 1]) ++s;
  return s;
}

void expect_consistent(const ContactList& c, const SharePlan& plan, int n) {
  const int shares = plan.shares();
  ASSERT_EQ(plan.first_particle.front(), 0);
  ASSERT_EQ(plan.first_particle.back(), n);
  ASSERT_TRUE(std::is_sorted(plan.first_particle.begin(), plan.first_particle.end()));
  // Exactly the pairs that cross, ascending, each in its i's share.
  std::vector<std::int64_t> crossing;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (share_of(plan, c.pairs()[k].i) != share_of(plan, c.pairs()[k].j)) crossing.push_back(static_cast<std::int64_t>(k));
  ASSERT_EQ(plan.boundary_pairs, crossing);
  for (int s = 0; s < shares; ++s)
    for (std::int64_t b = plan.first_boundary[s]; b < plan.first_boundary[s + 1]; ++b)
      EXPECT_EQ(share_of(plan, c.pairs()[plan.boundary_pairs[b]].i), s);
  // Each boundary pair arrives once, at its j's share, in summation order.
  ASSERT_EQ(plan.incoming.size(), crossing.size());
  for (int s = 0; s < shares; ++s)
    for (std::int64_t e = plan.first_incoming[s]; e < plan.first_incoming[s + 1]; ++e) {
      const SharePlan::Incoming in = plan.incoming[e];
      EXPECT_EQ(share_of(plan, in.particle), s);
      EXPECT_EQ(c.pairs()[plan.boundary_pairs[in.slot]].j, in.particle);
      if (e > plan.first_incoming[s]) {
        const SharePlan::Incoming before = plan.incoming[e - 1];
        EXPECT_TRUE(before.particle < in.particle ||
                    (before.particle == in.particle &&
                     c.pairs()[plan.boundary_pairs[before.slot]].i < c.pairs()[plan.boundary_pairs[in.slot]].i));
      }
    }
  // Every slot arrives exactly once.
  std::vector<bool> arrived(crossing.size(), false);
  for (const SharePlan::Incoming& in : plan.incoming) {
    ASSERT_FALSE(arrived[in.slot]);
    arrived[in.slot] = true;
  }
  // The ghosts: exactly the particles of the boundary pairs, once each,
  // ascending, each share's in its run; every slot's i and j found there.
  std::vector<std::int32_t> read;
  for (const std::int64_t k : crossing) {
    read.push_back(c.pairs()[k].i);
    read.push_back(c.pairs()[k].j);
  }
  std::sort(read.begin(), read.end());
  read.erase(std::unique(read.begin(), read.end()), read.end());
  ASSERT_EQ(plan.ghost_particle, read);
  ASSERT_EQ(plan.first_ghost.front(), 0);
  ASSERT_EQ(plan.first_ghost.back(), static_cast<std::int64_t>(read.size()));
  for (int s = 0; s < shares; ++s)
    for (std::int64_t g = plan.first_ghost[s]; g < plan.first_ghost[s + 1]; ++g)
      EXPECT_EQ(share_of(plan, plan.ghost_particle[g]), s);
  ASSERT_EQ(plan.ghost_pair.size(), crossing.size());
  for (std::size_t b = 0; b < crossing.size(); ++b) {
    EXPECT_EQ(plan.ghost_particle[plan.ghost_pair[b].i], c.pairs()[crossing[b]].i);
    EXPECT_EQ(plan.ghost_particle[plan.ghost_pair[b].j], c.pairs()[crossing[b]].j);
  }
}

TEST(SharePlan, ListsEveryCrossingPairOnceInSummationOrder) {
  const int n = 3000;
  const ContactList c = random_contacts(n, 40, 3);
  for (const std::vector<double>& speed :
       {std::vector<double>{1.0}, {1.0, 1.0}, {1.0, 1.0, 1.0}, {0.6, 1.4}, {1.0, 0.2, 1.0, 3.0, 1.0, 1.0, 1.0, 0.9}}) {
    const SharePlan plan = plan_shares(c, n, speed);
    ASSERT_EQ(plan.shares(), static_cast<int>(speed.size()));
    expect_consistent(c, plan, n);
  }
  EXPECT_TRUE(plan_shares(c, n, {1.0}).boundary_pairs.empty());
}

TEST(SharePlan, WorkFollowsTheThreadsSpeeds) {
  const int n = 20000;
  const ContactList c = random_contacts(n, 30, 4);
  // A thread three times as fast takes about three times the work.
  const SharePlan plan = plan_shares(c, n, {1.0, 3.0});
  EXPECT_NEAR(static_cast<double>(plan.work[1]) / static_cast<double>(plan.work[0]), 3.0, 0.01);
}

TEST(SharePlan, MoreSharesThanParticlesLeavesSomeEmpty) {
  const ContactList c = random_contacts(3, 3, 5);
  const SharePlan plan = plan_shares(c, 3, std::vector<double>(8, 1.0));
  expect_consistent(c, plan, 3);
}

}  // namespace
}  // namespace triax::dem
