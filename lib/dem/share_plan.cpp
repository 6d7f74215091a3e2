#include "dem/share_plan.hpp"

#include <algorithm>

namespace triax::dem {
namespace {

std::int64_t particle_work(const ContactList& c, std::int64_t p) {
  return StepWork::own_pair * (c.first_as_i[p + 1] - c.first_as_i[p]) + StepWork::particle;
}

// First particle of each share: share s ends where the work done reaches
// its part of the total, speed[0] + ... + speed[s] over the sum of all.
std::vector<std::int64_t> proportional_cut(const ContactList& c, std::int64_t n, const std::vector<double>& speed) {
  const auto count = static_cast<int>(speed.size());
  double total = 0.0, all_speed = 0.0;
  for (std::int64_t p = 0; p < n; ++p) total += static_cast<double>(particle_work(c, p));
  for (const double v : speed) all_speed += v;
  std::vector<std::int64_t> first(static_cast<std::size_t>(count) + 1, n);
  first[0] = 0;
  double done = 0.0, reach = 0.0;
  int s = 0;
  reach += speed[0];
  for (std::int64_t p = 0; p < n && s + 1 < count; ++p) {
    done += static_cast<double>(particle_work(c, p));
    while (s + 1 < count && done >= total * reach / all_speed) {
      first[++s] = p + 1;
      reach += speed[s];
    }
  }
  return first;
}

}  // namespace

SharePlan plan_shares(const ContactList& contacts, std::int64_t particle_count, const std::vector<double>& speed) {
  const auto count = static_cast<int>(speed.size());
  SharePlan plan;
  plan.first_particle = proportional_cut(contacts, particle_count, speed);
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

  // The ghosts: every particle of a boundary pair, once, ascending.
  constexpr std::int32_t kUnread = -1, kRead = -2;
  std::vector<std::int32_t> place(static_cast<std::size_t>(particle_count), kUnread);
  for (const std::int64_t k : plan.boundary_pairs) place[pairs[k].i] = place[pairs[k].j] = kRead;
  plan.first_ghost.assign(static_cast<std::size_t>(count) + 1, 0);
  for (int s = 0; s < count; ++s) {
    plan.first_ghost[s] = static_cast<std::int64_t>(plan.ghost_particle.size());
    for (std::int64_t p = first[s]; p < first[s + 1]; ++p)
      if (place[p] == kRead) {
        place[p] = static_cast<std::int32_t>(plan.ghost_particle.size());
        plan.ghost_particle.push_back(static_cast<std::int32_t>(p));
      }
  }
  plan.first_ghost[count] = static_cast<std::int64_t>(plan.ghost_particle.size());
  for (const std::int64_t k : plan.boundary_pairs) plan.ghost_pair.push_back({place[pairs[k].i], place[pairs[k].j]});

  plan.work.assign(static_cast<std::size_t>(count), 0);
  for (int s = 0; s < count; ++s) {
    for (std::int64_t p = first[s]; p < first[s + 1]; ++p) plan.work[s] += particle_work(contacts, p);
  }
  return plan;
}

}  // namespace triax::dem
