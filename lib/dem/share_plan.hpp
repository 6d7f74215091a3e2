#pragma once
// How one step's work is cut between threads. The particles are cut into
// shares of about equal work; a share's thread evaluates the pairs whose i
// is in the share and sums each pair's force into both particles as soon as
// it is computed, in pair order, which for every particle is its partners
// in ascending order: the same sums, bit for bit, whatever the cut. A pair
// whose j lies in a later share (a boundary pair) is evaluated by both
// shares' threads, from copies of its particles (the ghosts), each keeping
// its own copy of its contact state: the later share adds it to j first
// (its partners below the share come before any of its own), the earlier
// one to i in its place in the row. The same inputs give both the same
// bits, so the threads need not wait for each other within a step.
#include <cstdint>
#include <vector>

#include "dem/contact_list.hpp"

namespace triax::dem {

struct SharePlan {
  // Share s holds particles [first_particle[s], first_particle[s + 1]).
  std::vector<std::int64_t> first_particle;
  // Boundary pairs, ascending; share s's are [first_boundary[s],
  // first_boundary[s + 1]). A boundary pair's result is kept in the slot of
  // its place in this list.
  std::vector<std::int64_t> boundary_pairs;
  std::vector<std::int64_t> first_boundary;
  // The boundary pairs each share adds to its particles before anything
  // else, by particle and then partner ascending; share s's are
  // [first_incoming[s], first_incoming[s + 1]).
  struct Incoming {
    std::int32_t particle;
    std::int32_t slot;  // into boundary_pairs
  };
  std::vector<Incoming> incoming;
  std::vector<std::int64_t> first_incoming;
  // The particles the boundary pairs read, ascending; share s's are
  // [first_ghost[s], first_ghost[s + 1]). Each slot's i and j as places in
  // this list: the boundary pairs are evaluated from copies of these
  // particles (System's ghosts), written by their own share's thread, so
  // that no thread reads the particle arrays of another share.
  std::vector<std::int32_t> ghost_particle;
  std::vector<std::int64_t> first_ghost;
  std::vector<Pair> ghost_pair;  // by slot
  // Each share's work in StepWork units, as the cut counts it: its rows and
  // its particles. What a thread does besides (the boundary pairs it
  // evaluates again as their j's side) shows as a lower measured speed,
  // and the next cut gives it less.
  std::vector<std::int64_t> work;

  int shares() const { return static_cast<int>(first_particle.size()) - 1; }
};

// Work per particle, in instructions measured with callgrind on a dense
// binary packing: evaluating the pairs it owns (it is their i) and summing
// each into both particles, and integrating it (a wall candidate's force,
// summed by its share's thread, is left to the measured speeds).
struct StepWork {
  static constexpr std::int64_t own_pair = 164, particle = 150;
};

// Cut `particle_count` particles into one share per entry of `speed`, each
// with work in proportion to its entry (the measured speed of the thread
// that takes it), and list the boundary pairs. Any cut gives the same sums.
SharePlan plan_shares(const ContactList& contacts, std::int64_t particle_count, const std::vector<double>& speed);

}  // namespace triax::dem
