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

// A byte per pair that, unlike a char, cannot alias the step's doubles and
// pointers (after a store through a char the compiler reloads them all).
enum class Touching : bool { no = false, yes = true };

// Below this many pairs a team costs more than it saves (a rebuild's
// passes over the pairs, share_plan's boundary search).
inline constexpr std::int64_t kParallelMinimumPairs = 4096;

class ContactList {
 public:
  // Replace the candidates by new_pairs (sorted by (i, j)), keeping the
  // shear force of every pair present in both; rebuilds the row index.
  // new_pairs is left holding the old candidates' storage, for the next
  // search to fill (no fresh pages at each rebuild). On up to `threads`
  // threads, with the same result on any number.
  void rebuild(std::vector<Pair>& new_pairs, std::size_t particle_count, int threads = 1);

  // Seed histories (a restart): every given pair must be a candidate.
  // Returns the number of pairs that were not, which the caller reports.
  std::size_t restore_history(const std::vector<Pair>& pairs, const std::vector<Vec3>& shear_force);

  std::size_t size() const { return pair_.size(); }
  const std::vector<Pair>& pairs() const { return pair_; }

  // History: the tangential force on j, N (zero for pairs that do not
  // touch). The step sums each pair's force into its particles as it goes,
  // so no other result of a force evaluation is kept per pair.
  std::vector<Vec3> shear_force;
  // 1 where the last force evaluation found the pair touching, or where a
  // rebuild or restore gave it a history; 0 promises zero history, so a
  // pair that stays apart costs no writes.
  std::vector<Touching> touching;

  std::vector<double> normal_stiffness;  // kn = ball_ball_stiffness(k_i, k_j), fixed per pair

  // Pairs are sorted by (i, j), so the pairs in which p is the i side are
  // one contiguous run, first_as_i[p] .. first_as_i[p+1].
  std::vector<std::int64_t> first_as_i;

  // Fills normal_stiffness from per-particle stiffnesses (after rebuild).
  void set_normal_stiffness(const std::vector<double>& particle_stiffness, StiffnessReading reading,
                            int threads = 1);

 private:
  std::vector<Pair> pair_;
  std::vector<Vec3> spare_shear_force_;  // the last rebuild's old histories' storage
};

}  // namespace triax::dem
