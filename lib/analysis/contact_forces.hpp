#pragma once
// The touching ball-ball contacts of a state with their forces, one row per
// contact in dem::for_each_touching_pair's order (the one definition of
// "touching", so that these rows are exactly the contacts coordination,
// stresses and sub-networks count): what a force-chain view draws.
// Header only: a thin layer over dem/contact_visitors.hpp.
#include <cstdint>
#include <vector>

#include "analysis/subnetworks.hpp"
#include "dem/contact_visitors.hpp"
#include "dem/linear_contact.hpp"

namespace triax::analysis {

struct ContactForces {
  std::vector<std::int32_t> pairs;   // [M,2] row-major: particle indices i < j
  std::vector<double> normal_force;  // [M] N: kn delta, compression positive
  std::vector<double> force;         // [M,3] row-major, N: dem::contact_force, the force on j
                                     // (kn delta n + stored shear force, n from i to j)
  std::vector<std::uint8_t> kind;    // [M] Subnetwork: 0 CC, 1 CF, 2 FF

  std::size_t size() const { return kind.size(); }
};

inline ContactForces contact_forces(const dem::System& system) {
  const dem::ParticleSet& ps = system.particles();
  ContactForces out;
  dem::for_each_touching_pair(system, [&](const dem::TouchingPair& t) {
    out.pairs.push_back(t.pair.i);  // int32, as the engine numbers particles
    out.pairs.push_back(t.pair.j);
    out.normal_force.push_back(dem::normal_force(t.kn, t.overlap));
    const dem::Vec3 f = dem::contact_force(system, t);
    for (int c = 0; c < 3; ++c) out.force.push_back(f[c]);
    out.kind.push_back(
        static_cast<std::uint8_t>(ball_ball_subnetwork(ps.fraction[t.pair.i], ps.fraction[t.pair.j])));
  });
  return out;
}

}  // namespace triax::analysis
