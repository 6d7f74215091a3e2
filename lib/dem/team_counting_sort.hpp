#pragma once
// A stable counting sort shared by a team of threads, split by key: the
// thread that owns keys [first, last) reads the whole sequence twice, once
// to count the items of its keys (and those before them, its offset) and
// once to place its own. So no thread waits for another, no thread keeps a
// tally of every key (a per-thread tally of the cells took 36 bytes per
// particle on two threads), and the positions are the serial sort's on any
// team. Reading the sequence once per thread is cheap beside the scattered
// writes, which each thread does for its own keys only.
#include <omp.h>

#include <cstdint>
#include <vector>

namespace triax::dem {

// Called by every thread of the current team (or outside one, as a team of
// one). for_each(f) calls f(item) for the items in sequence order; key_of
// gives an item's key in [0, keys); place(item, position) receives each
// item's position, those of a key consecutive and in sequence order. On
// return start[k] is the first position of key k (start has keys + 1
// entries, sized by the caller) and fill[k] = start[k + 1] (scratch, sized
// keys). Returns the keys this thread placed: their items are in place
// when it returns, the others' after the caller's barrier.
struct KeyRange {
  std::int64_t first, last;
};

template <class Index, class ForEach, class KeyOf, class Place>
KeyRange team_counting_sort(std::int64_t keys, ForEach for_each, KeyOf key_of, Place place,
                            std::vector<Index>& start, std::vector<Index>& fill) {
  const int team = omp_get_num_threads(), t = omp_get_thread_num();
  const std::int64_t first = keys * t / team, last = keys * (t + 1) / team;
  Index before = 0;
  for (std::int64_t k = first; k < last; ++k) fill[k] = 0;
  for_each([&](const auto& item) {
    const std::int64_t k = key_of(item);
    if (k < first)
      ++before;
    else if (k < last)
      ++fill[k];
  });
  for (std::int64_t k = first; k < last; ++k) {
    const Index count = fill[k];
    start[k] = fill[k] = before;
    before += count;
  }
  if (t == team - 1) start[keys] = before;
  for_each([&](const auto& item) {
    const std::int64_t k = key_of(item);
    if (first <= k && k < last) place(item, fill[k]++);
  });
  return {first, last};
}

}  // namespace triax::dem
