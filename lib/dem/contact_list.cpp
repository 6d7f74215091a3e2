#include "dem/contact_list.hpp"

#include <omp.h>

#include <algorithm>

#include "dem/linear_contact.hpp"

namespace triax::dem {
namespace {

bool key_less(const Pair& a, const Pair& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); }

}  // namespace

void ContactList::rebuild(std::vector<Pair>& new_pairs, std::size_t particle_count, int threads) {
  std::vector<Vec3>& carried = spare_shear_force_;
  const auto m = static_cast<std::int64_t>(new_pairs.size());
  carried.resize(new_pairs.size());
  touching.resize(new_pairs.size());
  first_as_i.resize(particle_count + 1);
  // Each thread a run of the new pairs: the history by a merge walk over
  // the two sorted lists from where the run's first pair would be among
  // the old ones, and the row index where rows begin in the run. Every
  // element is written once, the same on any team.
#pragma omp parallel num_threads(m >= kParallelMinimumPairs ? threads : 1)
  {
    const int team = omp_get_num_threads(), t = omp_get_thread_num();
    const std::int64_t first = m * t / team, last = m * (t + 1) / team;
    auto old = static_cast<std::size_t>(
        first < last ? std::lower_bound(pair_.begin(), pair_.end(), new_pairs[first], key_less) - pair_.begin() : 0);
    for (std::int64_t k = first; k < last; ++k) {
      while (old < pair_.size() && key_less(pair_[old], new_pairs[k])) ++old;
      carried[k] = old < pair_.size() && pair_[old] == new_pairs[k] ? shear_force[old] : Vec3::Zero();
      touching[k] = carried[k] != Vec3::Zero() ? Touching::yes : Touching::no;
      // first_as_i[p]: the pairs whose i is below p.
      for (std::int64_t p = k == 0 ? 0 : new_pairs[k - 1].i + 1; p <= new_pairs[k].i; ++p) first_as_i[p] = k;
    }
    if (t == team - 1)
      for (auto p = static_cast<std::size_t>(m == 0 ? 0 : new_pairs[m - 1].i + 1); p <= particle_count; ++p)
        first_as_i[p] = m;
  }
  pair_.swap(new_pairs);
  shear_force.swap(carried);
}

void ContactList::set_normal_stiffness(const std::vector<double>& k, StiffnessReading reading, int threads) {
  const auto m = static_cast<std::int64_t>(pair_.size());
  normal_stiffness.resize(pair_.size());
#pragma omp parallel for num_threads(m >= kParallelMinimumPairs ? threads : 1) schedule(static)
  for (std::int64_t c = 0; c < m; ++c) normal_stiffness[c] = ball_ball_stiffness(reading, k[pair_[c].i], k[pair_[c].j]);
}

std::size_t ContactList::restore_history(const std::vector<Pair>& pairs,
                                         const std::vector<Vec3>& shear) {
  std::size_t missing = 0;
  std::size_t k = 0;
  for (std::size_t s = 0; s < pairs.size(); ++s) {
    while (k < pair_.size() && key_less(pair_[k], pairs[s])) ++k;
    if (k < pair_.size() && pair_[k] == pairs[s]) {
      shear_force[k] = shear[s];
      touching[k] = Touching::yes;
    } else
      ++missing;
  }
  return missing;
}

}  // namespace triax::dem
