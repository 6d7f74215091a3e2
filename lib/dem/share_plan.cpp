#include "dem/share_plan.hpp"

#include <algorithm>

namespace triax::dem {
namespace {

std::vector<std::int64_t> balanced_cut(const ContactList& c, std::int64_t n, std::int64_t wall_candidates,
                                       int count) {
  const auto cost = [&](std::int64_t p) {
    const std::int64_t own = c.first_as_i[p + 1] - c.first_as_i[p];
    return StepWork::own_pair * own + StepWork::summed_pair * (own + c.count_as_j[p]) + StepWork::particle;
  };
  const std::int64_t walls = StepWork::wall_candidate * wall_candidates;
  std::int64_t total = walls;
  for (std::int64_t p = 0; p < n; ++p) total += cost(p);
  std::vector<std::int64_t> first(static_cast<std::size_t>(count) + 1, n);
  first[0] = 0;
  std::int64_t done = walls;
  int s = 1;
  for (std::int64_t p = 0; p < n && s < count; ++p) {
    done += cost(p);
    while (s < count && done * count >= total * s) first[s++] = p + 1;
  }
  return first;
}

}  // namespace

SharePlan plan_shares(const ContactList& contacts, std::int64_t particle_count, std::int64_t wall_candidates,
                      int count) {
  SharePlan plan;
  plan.first_particle = balanced_cut(contacts, particle_count, wall_candidates, count);
  const std::vector<Pair>& pairs = contacts.pairs();
  const std::vector<std::int64_t>& first = plan.first_particle;
  // Share of a particle: the shares are few, so a walk beats a search.
  std::vector<std::int32_t> share_of(static_cast<std::size_t>(particle_count));
  for (int s = 0; s < count; ++s)
    std::fill(share_of.begin() + first[s], share_of.begin() + first[s + 1], s);

  plan.first_boundary.assign(static_cast<std::size_t>(count) + 1, 0);
  for (int s = 0; s < count; ++s) {
    plan.first_boundary[s] = static_cast<std::int64_t>(plan.boundary_pairs.size());
    for (std::int64_t k = contacts.first_as_i[first[s]]; k < contacts.first_as_i[first[s + 1]]; ++k)
      if (pairs[k].j >= first[s + 1]) plan.boundary_pairs.push_back(k);
  }
  plan.first_boundary[count] = static_cast<std::int64_t>(plan.boundary_pairs.size());

  // Slots ascend with the pair, and pairs sharing a j ascend with i: sorting
  // by (particle, slot) orders each particle's incoming partners.
  for (std::size_t slot = 0; slot < plan.boundary_pairs.size(); ++slot)
    plan.incoming.push_back({pairs[plan.boundary_pairs[slot]].j, static_cast<std::int32_t>(slot)});
  std::sort(plan.incoming.begin(), plan.incoming.end(), [](const SharePlan::Incoming& a, const SharePlan::Incoming& b) {
    return a.particle < b.particle || (a.particle == b.particle && a.slot < b.slot);
  });
  plan.first_incoming.assign(static_cast<std::size_t>(count) + 1, 0);
  std::size_t e = 0;
  for (int s = 0; s < count; ++s) {
    plan.first_incoming[s] = static_cast<std::int64_t>(e);
    while (e < plan.incoming.size() && share_of[plan.incoming[e].particle] == s) ++e;
  }
  plan.first_incoming[count] = static_cast<std::int64_t>(e);
  return plan;
}

}  // namespace triax::dem
