#include "dem/contact_list.hpp"

#include "dem/linear_contact.hpp"

namespace triax::dem {
namespace {

bool key_less(const Pair& a, const Pair& b) { return a.i < b.i || (a.i == b.i && a.j < b.j); }

}  // namespace

void ContactList::rebuild(std::vector<Pair>& new_pairs, std::size_t particle_count) {
  // Merge walk over the two sorted lists carries the history across.
  std::vector<Vec3>& carried = spare_shear_force_;
  carried.assign(new_pairs.size(), Vec3::Zero());
  std::size_t old = 0;
  for (std::size_t k = 0; k < new_pairs.size(); ++k) {
    while (old < pair_.size() && key_less(pair_[old], new_pairs[k])) ++old;
    if (old < pair_.size() && pair_[old] == new_pairs[k]) carried[k] = shear_force[old];
  }
  pair_.swap(new_pairs);
  shear_force.swap(carried);
  const std::size_t m = pair_.size();
  touching.resize(m);
  for (std::size_t k = 0; k < m; ++k) touching[k] = shear_force[k] != Vec3::Zero() ? Touching::yes : Touching::no;

  first_as_i.assign(particle_count + 1, 0);
  for (const Pair& p : pair_) ++first_as_i[p.i + 1];
  for (std::size_t p = 0; p < particle_count; ++p) first_as_i[p + 1] += first_as_i[p];
}

void ContactList::set_normal_stiffness(const std::vector<double>& k, StiffnessReading reading) {
  normal_stiffness.resize(pair_.size());
  for (std::size_t c = 0; c < pair_.size(); ++c) {
    normal_stiffness[c] = ball_ball_stiffness(reading, k[pair_[c].i], k[pair_[c].j]);
  }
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
