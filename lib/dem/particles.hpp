#pragma once
// The spheres, in structure-of-arrays form: one array per quantity, indexed
// by particle. Only the state that a restart needs lives here; mass,
// inertia and stiffness are derived from radius and material by System.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/types.hpp"

namespace triax::dem {

struct ParticleSet {
  std::vector<Vec3> position;          // m
  std::vector<Vec3> velocity;          // m/s (at the half step t - dt/2)
  std::vector<Vec3> angular_velocity;  // rad/s (at the half step)
  std::vector<double> radius;          // m
  std::vector<Fraction> fraction;
  // Who each particle is, whatever its index: the index it had when the
  // specimen was made (a packed specimen's first state) or its row in an
  // imported file. System renumbers particles for speed (space_order.hpp);
  // the id goes with the particle, so a user's numbering survives.
  std::vector<std::int64_t> id;

  std::size_t size() const { return radius.size(); }

  // Whether spheres i and j overlap (|x_j - x_i| < r_i + r_j), the test
  // the force law applies.
  bool overlap(std::size_t i, std::size_t j) const {
    const double rsum = radius[i] + radius[j];
    return (position[j] - position[i]).squaredNorm() < rsum * rsum;
  }

  // Append a particle at rest, its id its index.
  void add(const Vec3& x, double r, Fraction f) {
    id.push_back(static_cast<std::int64_t>(radius.size()));
    position.push_back(x);
    velocity.push_back(Vec3::Zero());
    angular_velocity.push_back(Vec3::Zero());
    radius.push_back(r);
    fraction.push_back(f);
  }
};

// What is wrong with a list of ids (each must be >= 0 and none repeated),
// as the end of a sentence naming the list ("holds -1, outside ..."), or
// empty if nothing is.
std::string id_fault(const std::vector<std::int64_t>& id);

}  // namespace triax::dem
