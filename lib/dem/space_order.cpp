#include "dem/space_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <tuple>

#include "dem/system.hpp"

namespace triax::dem {

namespace {

// Bit k of v to bit 3k (21 bits), or to bit 2k (21 bits).
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
std::uint64_t spread2(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 16) & 0x0000ffff0000ffffULL;
  v = (v | v << 8) & 0x00ff00ff00ff00ffULL;
  v = (v | v << 4) & 0x0f0f0f0f0f0f0f0fULL;
  v = (v | v << 2) & 0x3333333333333333ULL;
  v = (v | v << 1) & 0x5555555555555555ULL;
  return v;
}

}  // namespace

std::vector<std::size_t> spatial_order(const ParticleSet& ps, double cell, bool ties_by_position, ParticleOrder curve) {
  Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
  for (const auto& x : ps.position) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  // Each particle's cell, 21 bits per axis: its Z-order (Morton) code, or
  // its slab across the longest axis (the first of equals) above the 2D
  // code of the other two.
  int across = 0;
  for (int a = 1; a < 3; ++a)
    if (hi[a] - lo[a] > hi[across] - lo[across]) across = a;
  const int u = (across + 1) % 3, v = (across + 2) % 3;
  std::vector<std::uint64_t> code(ps.size());
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const Vec3 c = (ps.position[p] - lo) / cell;
    const auto at = [&](int a) { return static_cast<std::uint64_t>(c[a]); };
    code[p] = curve == ParticleOrder::slabs ? (at(across) & 0x1fffff) << 42 | spread2(at(u)) | spread2(at(v)) << 1
                                            : spread3(at(0)) | spread3(at(1)) << 1 | spread3(at(2)) << 2;
  }
  std::vector<std::size_t> order(ps.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (code[a] != code[b] || !ties_by_position) return code[a] < code[b];
    const Vec3 &x = ps.position[a], &y = ps.position[b];
    return std::tie(x[0], x[1], x[2]) < std::tie(y[0], y[1], y[2]);
  });
  return order;
}

ParticleSet reordered(const ParticleSet& ps, const std::vector<std::size_t>& order) {
  ParticleSet sorted;
  for (const std::size_t p : order) {
    sorted.add(ps.position[p], ps.radius[p], ps.fraction[p]);
    sorted.velocity.back() = ps.velocity[p];
    sorted.angular_velocity.back() = ps.angular_velocity[p];
    sorted.id.back() = ps.id[p];
  }
  return sorted;
}

SystemState reordered(const SystemState& s, const std::vector<std::size_t>& order) {
  SystemState out = s;
  out.particles = reordered(s.particles, order);
  std::vector<std::int32_t> renamed(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) renamed[order[k]] = static_cast<std::int32_t>(k);
  struct Entry {
    Pair pair;
    Vec3 shear_force;
  };
  std::vector<Entry> history(s.history_pairs.size());
  for (std::size_t c = 0; c < history.size(); ++c) {
    const std::int32_t i = renamed[s.history_pairs[c].i], j = renamed[s.history_pairs[c].j];
    const Vec3& f = s.history_shear_force[c];
    history[c] = i < j ? Entry{{i, j}, f} : Entry{{j, i}, -f};
  }
  std::sort(history.begin(), history.end(), [](const Entry& a, const Entry& b) {
    return std::tie(a.pair.i, a.pair.j) < std::tie(b.pair.i, b.pair.j);
  });
  for (std::size_t c = 0; c < history.size(); ++c) {
    out.history_pairs[c] = history[c].pair;
    out.history_shear_force[c] = history[c].shear_force;
  }
  return out;
}

double overlapping_pair_gap(const ParticleSet& ps, const std::vector<Pair>& candidates,
                            const std::vector<std::size_t>& order) {
  std::vector<std::int64_t> renamed;
  if (!order.empty()) {
    renamed.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) renamed[order[k]] = static_cast<std::int64_t>(k);
  }
  double gap = 0.0;
  for (const Pair& p : candidates) {
    if (!ps.overlap(p.i, p.j)) continue;
    gap += order.empty() ? p.j - p.i : std::abs(renamed[p.j] - renamed[p.i]);
  }
  return gap;
}

}  // namespace triax::dem
