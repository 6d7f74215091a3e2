// The team's counting sort places every item where a serial stable sort by
// key puts it, on any team, including teams larger than the key range.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "dem/team_counting_sort.hpp"

namespace triax::dem {
namespace {

struct Item {
  std::int64_t key;
  int order;  // its place in the sequence
};

std::vector<Item> sorted_on_team(const std::vector<Item>& items, std::int64_t keys, int team,
                                 std::vector<std::int64_t>& start) {
  std::vector<Item> out(items.size(), Item{-1, -1});
  start.assign(static_cast<std::size_t>(keys) + 1, -1);
  std::vector<std::int64_t> fill(static_cast<std::size_t>(keys));
#pragma omp parallel num_threads(team)
  {
    const KeyRange mine = team_counting_sort(
        keys,
        [&](auto visit) {
          for (const Item& item : items) visit(item);
        },
        [](const Item& item) { return item.key; }, [&](const Item& item, std::int64_t at) { out[at] = item; },
        start, fill);
    // Its own keys are complete when it returns: fill[k] ends key k.
    for (std::int64_t k = mine.first; k < mine.last; ++k)
      for (std::int64_t at = start[k]; at < fill[k]; ++at) EXPECT_EQ(out[at].key, k);
  }
  return out;
}

TEST(TeamCountingSort, EqualsAStableSortOnAnyTeam) {
  std::mt19937_64 rng(7);
  for (const std::int64_t keys : {1, 2, 5, 97, 1000}) {
    for (const int count : {0, 1, 3, 500, 20000}) {
      std::vector<Item> items(static_cast<std::size_t>(count));
      // Clustered keys leave many keys empty, as cells in a dilute box.
      std::uniform_int_distribution<std::int64_t> key(0, keys - 1), cluster(0, std::max<std::int64_t>(0, keys / 8));
      for (int n = 0; n < count; ++n) items[n] = {n % 3 == 0 ? cluster(rng) : key(rng), n};
      std::vector<Item> expected = items;
      std::stable_sort(expected.begin(), expected.end(), [](const Item& a, const Item& b) { return a.key < b.key; });
      for (const int team : {1, 2, 3, 8}) {
        std::vector<std::int64_t> start;
        const std::vector<Item> got = sorted_on_team(items, keys, team, start);
        ASSERT_EQ(got.size(), expected.size());
        for (std::size_t n = 0; n < got.size(); ++n) {
          ASSERT_EQ(got[n].order, expected[n].order) << keys << " keys, " << count << " items, team " << team;
        }
        for (std::int64_t k = 0; k <= keys; ++k) {
          const auto first_at_least = std::lower_bound(expected.begin(), expected.end(), k,
                                                       [](const Item& a, std::int64_t v) { return a.key < v; });
          EXPECT_EQ(start[k], first_at_least - expected.begin()) << "key " << k << ", team " << team;
        }
      }
    }
  }
}

TEST(TeamCountingSort, OutsideATeamSortsAlone) {
  const std::vector<Item> items{{2, 0}, {0, 1}, {2, 2}, {1, 3}, {0, 4}};
  std::vector<Item> out(items.size());
  std::vector<std::int64_t> start(4), fill(3);
  const KeyRange all = team_counting_sort(
      std::int64_t{3},
      [&](auto visit) {
        for (const Item& item : items) visit(item);
      },
      [](const Item& item) { return item.key; }, [&](const Item& item, std::int64_t at) { out[at] = item; }, start,
      fill);
  EXPECT_EQ(all.first, 0);
  EXPECT_EQ(all.last, 3);
  std::vector<int> order;
  for (const Item& item : out) order.push_back(item.order);
  EXPECT_EQ(order, (std::vector<int>{1, 4, 3, 0, 2}));
  EXPECT_EQ(start, (std::vector<std::int64_t>{0, 2, 3, 5}));
}

}  // namespace
}  // namespace triax::dem
