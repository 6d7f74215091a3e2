#pragma once
// A vector pre-test for the step's pair loop: of up to 64 consecutive
// candidate pairs, which may need the loop's attention, i.e. overlap or
// still hold a contact's history. Most candidates of a binary packing do
// neither (62 % at rest), and testing them one at a time, each with a
// branch that goes either way, was a fifth of the step. The filter only
// skips pairs: the loop tests every pair it lets through exactly as before,
// so the step's bits do not depend on it (or on whether the processor has
// it). It lets through every pair that is not clearly apart, by a margin
// far above any rounding.
#include <cstddef>
#include <cstdint>

#include "dem/contact_list.hpp"
#include "dem/neighbour_search.hpp"
#include "dem/types.hpp"

namespace triax::dem {

// A particle's centre and radius side by side, one 32-byte load.
struct alignas(32) PackedSphere {
  double x, y, z, r;
};

// Bit b is set for pairs[b] (b < count <= 64) if it may overlap or if
// touching[b] is yes.
using TouchFilter = std::uint64_t (*)(const Pair* pairs, const PackedSphere* spheres, const Touching* touching,
                                      int count);

// The AVX-512 filter where the processor has AVX-512, else null: test
// every pair. (A first version gathered x, y, z and r lane by lane, eight
// gathers for eight pairs: on this project's Zen 5 VM it was a quarter of
// the step, +15 % on one thread but -5 to -9 % on two. An AVX2 build of
// that one was 3 % slower than no filter, and was dropped.)
TouchFilter touch_filter();

// Below this share of candidate pairs overlapping, the filter pays: the
// 20k binary packing at rest has 38 % (filtered: faster), the 10k
// monodisperse one 70 % (the gathering filter was 17 % slower there).
inline constexpr double kTouchFilterBelowOverlapShare = 0.5;

}  // namespace triax::dem
