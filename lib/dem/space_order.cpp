#include "dem/space_order.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>
#include <tuple>

#include "dem/system.hpp"

namespace triax::dem {

std::vector<std::size_t> spatial_order(const ParticleSet& ps, double cell, bool ties_by_position) {
  // Morton (Z-order) code of each particle's cell: 21 bits per axis.
  const auto spread = [](std::uint64_t v) {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
  };
  Vec3 lo = Vec3::Constant(INFINITY);
  for (const auto& x : ps.position) lo = lo.cwiseMin(x);
  std::vector<std::uint64_t> code(ps.size());
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const Vec3 c = (ps.position[p] - lo) / cell;
    code[p] = spread(static_cast<std::uint64_t>(c[0])) | spread(static_cast<std::uint64_t>(c[1])) << 1 |
              spread(static_cast<std::uint64_t>(c[2])) << 2;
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
