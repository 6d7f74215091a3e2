// A rebuild carries each surviving pair's history across by its key and
// indexes the rows, the same on any team: checked against a map lookup
// and a count.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "dem/contact_list.hpp"
#include "test_systems.hpp"

namespace triax::dem {
namespace {

// Sorted random pairs among n particles, each kept with probability `keep`.
std::vector<Pair> random_pairs(int n, int reach, double keep, std::mt19937_64& rng) {
  std::vector<Pair> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < std::min(n, i + reach); ++j)
      if (testing::uniform(rng) < keep) pairs.push_back({i, j});
  return pairs;
}

TEST(ContactList, RebuildCarriesHistoryByKeyOnAnyTeam) {
  std::mt19937_64 rng(3);
  const int n = 6000;  // above the team's minimum of pairs
  const std::vector<Pair> before = random_pairs(n, 12, 0.4, rng);
  const std::vector<Pair> after = random_pairs(n, 12, 0.4, rng);
  ASSERT_GT(after.size(), 8192u);
  std::map<std::pair<int, int>, Vec3> history;
  for (int threads : {1, 2, 3}) {
    ContactList c;
    std::vector<Pair> first = before;
    c.rebuild(first, n, threads);
    // Histories on most old pairs, some exactly zero (a touching pair with
    // no shear: it carries no history).
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec3 f = k % 5 == 0 ? Vec3::Zero() : Vec3(1.0 + k, -0.5 * k, 1e-3 * k);
      c.shear_force[k] = f;
      history[{c.pairs()[k].i, c.pairs()[k].j}] = f;
    }
    std::vector<Pair> second = after;
    c.rebuild(second, n, threads);
    ASSERT_EQ(c.pairs(), after);
    ASSERT_EQ(c.shear_force.size(), after.size());
    ASSERT_EQ(c.touching.size(), after.size());
    for (std::size_t k = 0; k < after.size(); ++k) {
      const auto old = history.find({after[k].i, after[k].j});
      const Vec3 expected = old == history.end() ? Vec3::Zero() : old->second;
      ASSERT_EQ(c.shear_force[k], expected) << "pair " << k << ", " << threads << " threads";
      ASSERT_EQ(c.touching[k] == Touching::yes, expected != Vec3::Zero()) << "pair " << k;
    }
    std::vector<std::int64_t> rows(n + 1, 0);
    for (const Pair& p : after) ++rows[p.i + 1];
    for (int p = 0; p < n; ++p) rows[p + 1] += rows[p];
    EXPECT_EQ(c.first_as_i, rows) << threads << " threads";
  }
}

TEST(ContactList, RebuildToNoPairsLeavesEmptyRows) {
  ContactList c;
  std::mt19937_64 rng(5);
  std::vector<Pair> some = random_pairs(100, 5, 0.5, rng), none;
  c.rebuild(some, 100, 2);
  c.rebuild(none, 100, 2);
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(c.first_as_i, std::vector<std::int64_t>(101, 0));
}

}  // namespace
}  // namespace triax::dem
