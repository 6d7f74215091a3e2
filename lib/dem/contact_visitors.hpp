#pragma once
// The contacts touching now, as every measurement and analysis sees them:
// one definition of "touching" (positive overlap) and of a contact's force,
// so that coordination numbers, stresses, energies and sub-networks always
// count the same contacts. Forces are the last force evaluation's stored
// shear forces plus kn delta n from the current geometry (measurements.hpp).
#include <cstddef>

#include "dem/linear_contact.hpp"
#include "dem/system.hpp"

namespace triax::dem {

// A touching ball-ball contact: the candidate's index k in contacts(), its
// pair (i < j), the branch x_j - x_i, its length, the overlap (> 0) and the
// pair's normal stiffness.
struct TouchingPair {
  std::size_t k;
  Pair pair;
  Vec3 branch;
  double distance;
  double overlap;
  double kn;
};

// Visit every ball-ball contact with positive overlap, in candidate order.
template <class F>
void for_each_touching_pair(const System& system, F&& visit) {
  const ParticleSet& ps = system.particles();
  const ContactList& c = system.contacts();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Pair pr = c.pairs()[k];
    const Vec3 branch = ps.position[pr.j] - ps.position[pr.i];
    const double distance = branch.norm();
    const double overlap = ps.radius[pr.i] + ps.radius[pr.j] - distance;
    if (overlap > 0.0) visit(TouchingPair{k, pr, branch, distance, overlap, c.normal_stiffness[k]});
  }
}

// The force on j of a touching pair: kn delta n plus the stored shear force.
inline Vec3 contact_force(const System& system, const TouchingPair& t) {
  return normal_force(t.kn, t.overlap) * (t.branch / t.distance) + system.contacts().shear_force[t.k];
}

// Visit every ball-wall contact touching now: (particle, wall, overlap > 0),
// by particle, then wall in the order x-, x+, y-, y+, z-, z+.
template <class F>
void for_each_wall_contact(const System& system, F&& visit) {
  const ParticleSet& ps = system.particles();
  const Walls& walls = system.walls();
  for (std::size_t p = 0; p < ps.size(); ++p)
    for (int w = 0; w < kWallCount; ++w) {
      const double overlap = wall_overlap(w, walls.position[w], ps.position[p], ps.radius[p]);
      if (overlap > 0.0) visit(p, w, overlap);
    }
}

}  // namespace triax::dem
