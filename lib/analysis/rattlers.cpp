#include "analysis/rattlers.hpp"

#include <numbers>
#include <stdexcept>

#include "dem/contact_visitors.hpp"
#include "dem/measurements.hpp"

namespace triax::analysis {
namespace {

// Touching ball-ball contacts as adjacency lists (CSR), and each
// particle's wall contacts: what the iterative rule needs to recount.
struct ContactGraph {
  std::vector<std::int32_t> wall_contacts;
  std::vector<std::size_t> first;  // neighbours of p: neighbour[first[p] .. first[p + 1])
  std::vector<std::int32_t> neighbour;

  explicit ContactGraph(const dem::System& system) : wall_contacts(system.particles().size(), 0) {
    const std::size_t n = system.particles().size();
    std::vector<dem::Pair> pairs;
    dem::for_each_touching_pair(system, [&](const dem::TouchingPair& t) { pairs.push_back(t.pair); });
    dem::for_each_wall_contact(system, [&](std::size_t p, int, double) { ++wall_contacts[p]; });
    first.assign(n + 1, 0);
    for (const dem::Pair& q : pairs) {
      ++first[static_cast<std::size_t>(q.i) + 1];
      ++first[static_cast<std::size_t>(q.j) + 1];
    }
    for (std::size_t p = 0; p < n; ++p) first[p + 1] += first[p];
    neighbour.resize(first[n]);
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for (const dem::Pair& q : pairs) {
      neighbour[fill[static_cast<std::size_t>(q.i)]++] = q.j;
      neighbour[fill[static_cast<std::size_t>(q.j)]++] = q.i;
    }
  }

  std::int32_t coordination(std::size_t p) const {
    return wall_contacts[p] + static_cast<std::int32_t>(first[p + 1] - first[p]);
  }
};

}  // namespace

std::vector<std::uint8_t> rattlers(const std::vector<std::int32_t>& coordination, int min_contacts) {
  std::vector<std::uint8_t> out(coordination.size());
  for (std::size_t p = 0; p < coordination.size(); ++p) out[p] = coordination[p] < min_contacts ? 1 : 0;
  return out;
}

std::vector<std::uint8_t> rattlers(const dem::System& system, const RattlerRule& rule) {
  if (rule.min_contacts < 0) throw std::invalid_argument("rattlers: min_contacts must be >= 0");
  const ContactGraph graph(system);
  const std::size_t n = system.particles().size();
  std::vector<std::int32_t> z(n);
  for (std::size_t p = 0; p < n; ++p) z[p] = graph.coordination(p);
  std::vector<std::uint8_t> out = rattlers(z, rule.min_contacts);
  if (!rule.iterative) return out;
  // Peel: removing a rattler takes one contact from each neighbour still in.
  std::vector<std::int32_t> stack;
  for (std::size_t p = 0; p < n; ++p)
    if (out[p]) stack.push_back(static_cast<std::int32_t>(p));
  while (!stack.empty()) {
    const auto p = static_cast<std::size_t>(stack.back());
    stack.pop_back();
    for (std::size_t e = graph.first[p]; e < graph.first[p + 1]; ++e) {
      const auto q = static_cast<std::size_t>(graph.neighbour[e]);
      if (out[q]) continue;
      if (--z[q] < rule.min_contacts) {
        out[q] = 1;
        stack.push_back(static_cast<std::int32_t>(q));
      }
    }
  }
  return out;
}

SkeletonSummary skeleton_summary(const dem::System& system, const std::vector<std::uint8_t>& rattler) {
  const dem::ParticleSet& ps = system.particles();
  if (rattler.size() != ps.size()) throw std::invalid_argument("skeleton_summary: one rattler flag per particle");
  const ContactGraph graph(system);
  double vs = 0.0, vr = 0.0, z_all = 0.0, z_mech = 0.0;
  std::size_t fines = 0, fine_rattlers = 0, all_rattlers = 0;
  for (std::size_t p = 0; p < ps.size(); ++p) {
    const double r = ps.radius[p];
    const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    vs += v;
    z_all += graph.coordination(p);
    const bool fine = ps.fraction[p] == dem::Fraction::fine;
    fines += fine;
    if (rattler[p]) {
      vr += v;
      ++all_rattlers;
      fine_rattlers += fine;
      continue;
    }
    z_mech += graph.wall_contacts[p];
    for (std::size_t e = graph.first[p]; e < graph.first[p + 1]; ++e)
      z_mech += rattler[static_cast<std::size_t>(graph.neighbour[e])] ? 0 : 1;
  }
  SkeletonSummary s;
  const double n = static_cast<double>(ps.size());
  const double vv = system.walls().volume() - vs;
  s.void_ratio = vv / vs;
  s.skeleton_void_ratio = (vv + vr) / (vs - vr);
  s.mean_coordination = n > 0 ? z_all / n : 0.0;
  const double mechanical = n - static_cast<double>(all_rattlers);
  s.mechanical_coordination = mechanical > 0 ? z_mech / mechanical : 0.0;
  const std::size_t coarse = ps.size() - fines, coarse_rattlers = all_rattlers - fine_rattlers;
  s.rattler_fraction_fines = fines > 0 ? static_cast<double>(fine_rattlers) / static_cast<double>(fines) : 0.0;
  s.rattler_fraction_coarse =
      coarse > 0 ? static_cast<double>(coarse_rattlers) / static_cast<double>(coarse) : 0.0;
  s.rattler_fraction = n > 0 ? static_cast<double>(all_rattlers) / n : 0.0;
  s.rattler_count = static_cast<std::int64_t>(all_rattlers);
  return s;
}

SkeletonSummary skeleton_summary(const dem::System& system, const RattlerRule& rule) {
  return skeleton_summary(system, rattlers(system, rule));
}

}  // namespace triax::analysis
