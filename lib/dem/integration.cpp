#include "dem/integration.hpp"

#include <algorithm>
#include <cmath>

namespace triax::dem {

namespace {

// Components [begin, end) of one block: the damped velocity update, then
// the position update.
[[gnu::always_inline]] inline void update_block(double* v, double* x, const double* f, const double* scale,
                                                double alpha, double dt, std::int64_t begin, std::int64_t end) {
  for (std::int64_t e = begin; e < end; ++e) {
    // sign(v) as a selection: the same -1, 0 or +1 an integer sign gave.
    const double sign = v[e] > 0.0 ? 1.0 : (v[e] < 0.0 ? -1.0 : 0.0);
    v[e] = v[e] + (f[e] - alpha * std::abs(f[e]) * sign) * scale[e];
  }
  if (x != nullptr)
    for (std::int64_t e = begin; e < end; ++e) x[e] += v[e] * dt;
}

[[gnu::always_inline]] inline double fastest_of(const double* v, std::int64_t first, std::int64_t last) {
  double fastest = 0.0;
  for (std::int64_t p = first; p < last; ++p) {
    const double* u = v + 3 * p;
    fastest = std::max(fastest, u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  }
  return fastest;
}

// In blocks that stay in the first-level cache between the loops; a whole
// number of particles each.
constexpr std::int64_t kBlock = 384;

}  // namespace

// Three builds, chosen when the program loads, as contact_batch.cpp's; no
// contraction or reordering (-ffp-contract=off, no fast-math).
[[gnu::target_clones("avx512f", "avx2", "default")]] void damped_update(double* v, double* x, const double* f,
                                                            const double* scale, double alpha, double dt,
                                                            std::int64_t first, std::int64_t last) {
  for (std::int64_t begin = first; begin < last; begin += kBlock)
    update_block(v, x, f, scale, alpha, dt, begin, std::min(last, begin + kBlock));
}

[[gnu::target_clones("avx512f", "avx2", "default")]] double damped_update_fastest(
    double* v, double* x, const double* f, const double* scale, double alpha, double dt, std::int64_t first,
    std::int64_t last) {
  // The speeds read while the block is still in the cache: one pass over
  // the velocities instead of two.
  double fastest = 0.0;
  for (std::int64_t begin = 3 * first; begin < 3 * last; begin += kBlock) {
    const std::int64_t end = std::min(3 * last, begin + kBlock);
    update_block(v, x, f, scale, alpha, dt, begin, end);
    fastest = std::max(fastest, fastest_of(v, begin / 3, end / 3));
  }
  return fastest;
}

}  // namespace triax::dem
