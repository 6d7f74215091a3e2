#pragma once
// The ball-ball contact list: candidate pairs from the neighbour search,
// each with its history (the stored tangential force) and the results of
// the last force evaluation. It is the one owner of contact history: a
// rebuild carries the history of every surviving pair across by its key.
#include <cstdint>
#include <vector>

#include "dem/material.hpp"
#include "dem/neighbour_search.hpp"
#include "dem/types.hpp"

namespace triax::dem {

class ContactList {
 public:
  // Replace the candidates by new_pairs (sorted by (i, j)), keeping the
  // shear force of every pair present in both; rebuilds the gather index.
  void rebuild(std::vector<Pair> new_pairs, std::size_t particle_count);

  // Seed histories (a restart): every given pair must be a candidate.
  // Returns the number of pairs that were not, which the caller reports.
  std::size_t restore_history(const std::vector<Pair>& pairs, const std::vector<Vec3>& shear_force);

  std::size_t size() const { return pair_.size(); }
  const std::vector<Pair>& pairs() const { return pair_; }

  // History, and what the last force evaluation wrote (one writer per pair;
  // zero for pairs that do not touch). The torque terms are lever
  // (n x f_s), which the gather subtracts from each side's torque; they sit
  // side by side because the gather reads them together, apart from the
  // forces because a frictionless step reads the forces only.
  struct TorqueTerms {
    Vec3 i;  // lever_i (n x f_s), N m
    Vec3 j;  // lever_j (n x f_s), N m
  };
  std::vector<Vec3> shear_force;  // the tangential force on j, N
  std::vector<Vec3> force_on_j;   // exerted by i on j, N
  std::vector<TorqueTerms> torque_terms;
  // 1 where the last force evaluation found the pair touching, or where a
  // rebuild or restore gave it a history; 0 promises zero history and zero
  // results, so a pair that stays apart costs no writes.
  std::vector<std::uint8_t> touching;

  std::vector<double> normal_stiffness;  // kn = ball_ball_stiffness(k_i, k_j), fixed per pair

  // Gather index. Pairs are sorted by (i, j), so the pairs in which p is
  // the i side are one contiguous run, first_as_i[p] .. first_as_i[p+1];
  // the pairs in which p is the j side are listed in as_j[as_j_offset[p] ..
  // as_j_offset[p+1]), ascending. Summing the j-side list, then the i-side
  // run, visits p's partners in ascending order: a fixed summation order
  // whatever the thread count and whenever the list was rebuilt.
  std::vector<std::int64_t> first_as_i;
  std::vector<std::int64_t> as_j_offset;
  std::vector<std::int64_t> as_j;

  // Fills normal_stiffness from per-particle stiffnesses (after rebuild).
  void set_normal_stiffness(const std::vector<double>& particle_stiffness, StiffnessReading reading);

 private:
  std::vector<Pair> pair_;
};

}  // namespace triax::dem
