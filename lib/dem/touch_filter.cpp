#include "dem/touch_filter.hpp"

// GCC 12's AVX-512 headers leave the unused lanes of some intrinsics'
// results "undefined", which -Wmaybe-uninitialized reports as a use of an
// uninitialised value (GCC bug 105593, fixed in 13); the values are not read.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

#include <cstring>

namespace triax::dem {
namespace {

static_assert(sizeof(Pair) == 8 && sizeof(PackedSphere) == 32 && sizeof(Touching) == 1);

// Pair l's (x_j - x_i, y_j - y_i, z_j - z_i, r_i + r_j), from two loads.
[[gnu::target("avx512f")]] inline __m256d branch_and_reach(const Pair& p, const PackedSphere* s) {
  const __m256d i = _mm256_load_pd(&s[p.i].x), j = _mm256_load_pd(&s[p.j].x);
  return _mm256_blend_pd(_mm256_sub_pd(j, i), _mm256_add_pd(j, i), 0b1000);
}

// Eight pairs per round: each pair's (bx, by, bz, rsum) from its two
// spheres, the eight turned into four vectors of eight (x, y, z, rsum), the
// lanes in the order 0 1 4 5 2 3 6 7 (unscrambled in the mask). A partial
// last round repeats its first pair in the missing lanes.
[[gnu::target("avx512f")]] std::uint64_t filter_avx512(const Pair* pairs, const PackedSphere* spheres,
                                                       const Touching* touching, int count) {
  std::uint64_t through = 0;
  for (int b = 0; b < count; b += 8) {
    const int lanes = count - b < 8 ? count - b : 8;
    const Pair* p = pairs + b;
    __m256d v[8];
    for (int l = 0; l < 8; ++l) v[l] = branch_and_reach(p[l < lanes ? l : 0], spheres);
    const __m512d a = _mm512_insertf64x4(_mm512_castpd256_pd512(v[0]), v[4], 1);
    const __m512d c = _mm512_insertf64x4(_mm512_castpd256_pd512(v[1]), v[5], 1);
    const __m512d e = _mm512_insertf64x4(_mm512_castpd256_pd512(v[2]), v[6], 1);
    const __m512d g = _mm512_insertf64x4(_mm512_castpd256_pd512(v[3]), v[7], 1);
    const __m512d xz01 = _mm512_unpacklo_pd(a, c), yw01 = _mm512_unpackhi_pd(a, c);
    const __m512d xz23 = _mm512_unpacklo_pd(e, g), yw23 = _mm512_unpackhi_pd(e, g);
    const __m512d bx = _mm512_shuffle_f64x2(xz01, xz23, 0b10001000);
    const __m512d bz = _mm512_shuffle_f64x2(xz01, xz23, 0b11011101);
    const __m512d by = _mm512_shuffle_f64x2(yw01, yw23, 0b10001000);
    const __m512d rsum = _mm512_shuffle_f64x2(yw01, yw23, 0b11011101);
    // Through unless clearly apart: not (|b|^2 >= rsum^2 (1 + 2^-20)).
    const __m512d dist2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(bx, bx), _mm512_mul_pd(by, by)), _mm512_mul_pd(bz, bz));
    const __m512d limit = _mm512_mul_pd(_mm512_mul_pd(rsum, rsum), _mm512_set1_pd(1.0 + 0x1.0p-20));
    const unsigned scrambled = _mm512_cmp_pd_mask(dist2, limit, _CMP_NGE_UQ);
    const unsigned near = (scrambled & 0xc3u) | ((scrambled & 0x0cu) << 2) | ((scrambled & 0x30u) >> 2);
    // The history flags, one byte each (0 or 1).
    std::uint64_t flags = 0;
    std::memcpy(&flags, touching + b, static_cast<std::size_t>(lanes));
    const unsigned held = static_cast<unsigned>(
        _mm_movemask_epi8(_mm_cmpgt_epi8(_mm_cvtsi64_si128(static_cast<long long>(flags)), _mm_setzero_si128())));
    const unsigned live = (1u << lanes) - 1u;
    through |= static_cast<std::uint64_t>((near | held) & live) << b;
  }
  return through;
}

}  // namespace

TouchFilter touch_filter() {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f") ? filter_avx512 : nullptr;
}

}  // namespace triax::dem
