#include "dem/share_plan.hpp"

#include <algorithm>

#include "dem/team_counting_sort.hpp"

namespace triax::dem {
namespace {

// The work of particles [0, p): their rows and themselves.
std::int64_t work_before(const ContactList& c, std::int64_t p) {
  return StepWork::own_pair * c.first_as_i[p] + StepWork::particle * p;
}

// First particle of each share: share s ends with the first particle at
// which the work done reaches its part of the total, speed[0] + ... +
// speed[s] over the sum of all. The work grows with the particle, so a
// bisection finds it (the work is a whole number of units, exact as a
// double far beyond any particle count).
std::vector<std::int64_t> proportional_cut(const ContactList& c, std::int64_t n, const std::vector<double>& speed) {
  const auto count = static_cast<int>(speed.size());
  double all_speed = 0.0;
  for (const double v : speed) all_speed += v;
  const auto total = static_cast<double>(work_before(c, n));
  std::vector<std::int64_t> first(static_cast<std::size_t>(count) + 1, n);
  first[0] = 0;
  double reach = 0.0;
  for (int s = 1; s < count; ++s) {
    reach += speed[s - 1];
    const double due = total * reach / all_speed;
    // The least q in [1, n] with work_before(q) >= due, or n.
    std::int64_t lo = 1, hi = n;
    while (lo < hi) {
      const std::int64_t mid = lo + (hi - lo) / 2;
      if (static_cast<double>(work_before(c, mid)) >= due)
        hi = mid;
      else
        lo = mid + 1;
    }
    first[s] = std::min(lo, n);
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

  // Each share's rows searched by the thread that will step it (share s
  // goes to thread s), which is also, after a rebuild, about the one that
  // sorted them: one thread reading every row took 0.5 ms a plan at 20k on
  // the 2-core VM when the cores were on different core complexes, as
  // half the rows came from the other one.
  std::vector<std::vector<std::int64_t>> crossing(static_cast<std::size_t>(count));
  const std::int64_t rows = contacts.first_as_i[particle_count];
#pragma omp parallel for num_threads(rows >= kParallelMinimumPairs ? count : 1) schedule(static, 1)
  for (int s = 0; s < count; ++s)
    for (std::int64_t k = contacts.first_as_i[first[s]]; k < contacts.first_as_i[first[s + 1]]; ++k)
      if (pairs[k].j >= first[s + 1]) crossing[s].push_back(k);
  plan.first_boundary.assign(static_cast<std::size_t>(count) + 1, 0);
  for (int s = 0; s < count; ++s) {
    plan.first_boundary[s] = static_cast<std::int64_t>(plan.boundary_pairs.size());
    plan.boundary_pairs.insert(plan.boundary_pairs.end(), crossing[s].begin(), crossing[s].end());
  }
  plan.first_boundary[count] = static_cast<std::int64_t>(plan.boundary_pairs.size());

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

  // Each particle's incoming pairs in slot order, which for pairs sharing
  // a j is ascending i: a counting sort of the slots by their j's place
  // among the ghosts (ascending with the particle; a comparison sort of
  // the 2,600 slots at 20k took 0.12 ms).
  const auto ghost_count = static_cast<std::int64_t>(plan.ghost_particle.size());
  const auto slots = static_cast<std::int64_t>(plan.boundary_pairs.size());
  std::vector<std::int64_t> start(static_cast<std::size_t>(ghost_count) + 1), fill(static_cast<std::size_t>(ghost_count));
  plan.incoming.resize(static_cast<std::size_t>(slots));
  team_counting_sort(
      ghost_count,
      [&](auto visit) {
        for (std::int64_t slot = 0; slot < slots; ++slot) visit(slot);
      },
      [&](std::int64_t slot) { return plan.ghost_pair[slot].j; },
      [&](std::int64_t slot, std::int64_t at) {
        plan.incoming[at] = {pairs[plan.boundary_pairs[slot]].j, static_cast<std::int32_t>(slot)};
      },
      start, fill);
  // Shares in particle order: a share's incoming pairs end where its
  // particles do (none arrives in the first share).
  plan.first_incoming.assign(static_cast<std::size_t>(count) + 1, 0);
  std::size_t e = 0;
  for (int s = 0; s < count; ++s) {
    plan.first_incoming[s] = static_cast<std::int64_t>(e);
    while (e < plan.incoming.size() && plan.incoming[e].particle < first[s + 1]) ++e;
  }
  plan.first_incoming[count] = static_cast<std::int64_t>(e);

  plan.work.resize(static_cast<std::size_t>(count));
  for (int s = 0; s < count; ++s) plan.work[s] = work_before(contacts, first[s + 1]) - work_before(contacts, first[s]);
  return plan;
}

}  // namespace triax::dem
