// The forces and torques one step evaluates, against a brute-force sum of
// the law over every pair and wall, on the frictional path and on the
// frictionless one (which skips the tangential law, the torques and the
// spins, and must not change the answer).
#include <gtest/gtest.h>

#include <random>

#include "dem/linear_contact.hpp"
#include "test_systems.hpp"

namespace triax::dem {
namespace {

// A jittered, overlapping binary lattice with random velocities and spins,
// pressed by the walls: many ball-ball and ball-wall contacts.
System moving_packing(double friction) {
  const double r = testing::kCoarseRadius;
  std::mt19937_64 rng(5);
  ParticleSet ps;
  const int n = 6;
  const double spacing = 1.95 * r;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const bool fine = (x + 2 * y + z) % 4 == 0;
        const Vec3 jitter(testing::uniform(rng) - 0.5, testing::uniform(rng) - 0.5, testing::uniform(rng) - 0.5);
        ps.add(Vec3(x, y, z) * spacing + Vec3::Constant(r) + 0.02 * r * jitter, fine ? 0.25 * r : r,
               fine ? Fraction::fine : Fraction::coarse);
        ps.velocity.back() = Vec3(testing::uniform(rng) - 0.5, testing::uniform(rng), testing::uniform(rng)) * 0.1;
        ps.angular_velocity.back() = Vec3(testing::uniform(rng), testing::uniform(rng) - 0.5, 0.3) * 1e3;
      }
  const Walls walls = make_box_walls(Vec3::Constant(0.01 * r), Vec3::Constant((n - 1) * spacing + 1.99 * r));
  Material material;
  material.friction = friction;
  return System(ps, walls, material, Numerics{});
}

struct Loads {
  std::vector<Vec3> force, torque;
  int contacts = 0;
};

// Every pair i < j and every wall, with zero shear history (a first step).
Loads brute_force(const System& s) {
  const ParticleSet& ps = s.particles();
  const std::size_t n = ps.size();
  Loads out{std::vector<Vec3>(n, Vec3::Zero()), std::vector<Vec3>(n, Vec3::Zero())};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const Vec3 branch = ps.position[j] - ps.position[i];
      if (branch.norm() >= ps.radius[i] + ps.radius[j]) continue;
      const double kn = series_stiffness(s.stiffness(i), s.stiffness(j));
      Vec3 shear = Vec3::Zero();
      const ContactResult c =
          linear_contact(branch, branch.norm(), ps.radius[i], ps.radius[j], kn, kn, s.material().friction,
                         s.timestep(), ps.velocity[i], ps.velocity[j], ps.angular_velocity[i],
                         ps.angular_velocity[j], shear);
      out.force[j] += c.force_on_j;
      out.force[i] -= c.force_on_j;
      out.torque[i] -= c.lever_i * c.n_cross_fs;
      out.torque[j] -= c.lever_j * c.n_cross_fs;
      ++out.contacts;
    }
  for (int w = 0; w < kWallCount; ++w)
    for (std::size_t p = 0; p < n; ++p) {
      const int a = wall_axis(w);
      const double overlap = ps.radius[p] - wall_inward_sign(w) * (ps.position[p][a] - s.walls().position[w]);
      if (overlap > 0) out.force[p][a] += wall_inward_sign(w) * s.wall_contact_stiffness(p) * overlap;
    }
  return out;
}

void expect_step_matches_brute_force(double friction) {
  System s = moving_packing(friction);
  const Loads expected = brute_force(s);
  ASSERT_GT(expected.contacts, 200);
  const std::vector<Vec3> spin_before = s.particles().angular_velocity;
  s.step();
  double scale = 0;
  for (const Vec3& f : expected.force) scale = std::max(scale, f.norm());
  double torque_scale = 0;
  for (const Vec3& t : expected.torque) torque_scale = std::max(torque_scale, t.norm());
  for (std::size_t p = 0; p < expected.force.size(); ++p) {
    // The engine sums in another order: agreement to rounding.
    EXPECT_LT((s.force()[p] - expected.force[p]).norm(), 1e-12 * scale) << "particle " << p;
    EXPECT_LT((s.torque()[p] - expected.torque[p]).norm(), 1e-12 * torque_scale + 1e-300) << "particle " << p;
  }
  if (friction == 0.0) {
    EXPECT_EQ(torque_scale, 0.0);
    // No torque: the spins stay exactly as they were.
    for (std::size_t p = 0; p < spin_before.size(); ++p)
      EXPECT_EQ(s.particles().angular_velocity[p], spin_before[p]) << "particle " << p;
  } else {
    EXPECT_GT(torque_scale, 0.0);
  }
}

TEST(StepForces, TheFrictionalStepSumsTheLawOverEveryContact) { expect_step_matches_brute_force(0.5); }

TEST(StepForces, TheFrictionlessStepGivesTheFullLawsForcesWithoutTorques) { expect_step_matches_brute_force(0.0); }

}  // namespace
}  // namespace triax::dem
