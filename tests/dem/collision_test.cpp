// Head-on collisions without damping: a linear spring contact lasts half a
// period, pi sqrt(m_eff / kn), and gives back all the energy (restitution 1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem/linear_contact.hpp"
#include "dem/system.hpp"
#include "test_systems.hpp"

namespace triax::dem {
namespace {

using testing::kCoarseRadius;

struct Impact {
  double duration;
  double speed_in;
  double speed_out;
};

// Step until the gap has opened again; the contact start and end times are
// interpolated linearly within the step where the gap changes sign.
template <class Gap, class Speed>
Impact measure_impact(System& system, Gap gap, Speed speed) {
  Impact out{0, speed(system), 0};
  double t_start = -1, t_end = -1;
  double previous = gap(system), t_prev = system.time();
  for (int s = 0; s < 2000000 && t_end < 0; ++s) {
    system.step();
    const double g = gap(system), t = system.time();
    if (t_start < 0 && previous > 0 && g <= 0) t_start = t_prev + (t - t_prev) * previous / (previous - g);
    if (t_start >= 0 && previous <= 0 && g > 0) t_end = t_prev + (t - t_prev) * previous / (previous - g);
    previous = g;
    t_prev = t;
  }
  EXPECT_GE(t_end, 0) << "the particles never separated";
  out.duration = t_end - t_start;
  out.speed_out = speed(system);
  return out;
}

// Positions at integer steps, velocities at half steps: the first step
// after separation already carries the exit velocity (no force acts).

TEST(Collision, TwoSpheresHeadOnLastHalfAPeriodAndRestituteFully) {
  const double r = kCoarseRadius, v0 = 0.01;
  ParticleSet ps;
  ps.add(Vec3(-r - 1e-7, 0, 0), r, Fraction::coarse);
  ps.add(Vec3(r + 1e-7, 0, 0), r, Fraction::coarse);
  ps.velocity[0] = Vec3(v0, 0, 0);
  ps.velocity[1] = Vec3(-v0, 0, 0);
  const double box = 10 * r;
  System system(ps, make_box_walls(Vec3::Constant(-box), Vec3::Constant(box)), testing::undamped(),
                testing::with_safety(0.01));
  const auto gap = [](const System& s) {
    return (s.particles().position[1] - s.particles().position[0]).norm() - 2 * kCoarseRadius;
  };
  const auto speed = [](const System& s) {
    return s.particles().velocity[0].x() - s.particles().velocity[1].x();
  };
  const Impact impact = measure_impact(system, gap, speed);

  // m_eff = m/2 for equal spheres; kn = k0 r k0 r / (k0 r + k0 r) (PHYSICS.md).
  const double m = system.mass(0);
  const double kn = series_stiffness(system.stiffness(0), system.stiffness(1));
  const double expected = std::numbers::pi * std::sqrt(0.5 * m / kn);
  EXPECT_NEAR(impact.duration / expected, 1.0, 1e-3);
  EXPECT_NEAR(-impact.speed_out / impact.speed_in, 1.0, 1e-3);
}

TEST(Collision, SphereOnWallUsesTheSeriesWallStiffness) {
  const double r = kCoarseRadius, v0 = 0.01;
  ParticleSet ps;
  ps.add(Vec3(r + 1e-7, 0, 0), r, Fraction::coarse);
  ps.velocity[0] = Vec3(-v0, 0, 0);
  System system(ps, make_box_walls(Vec3(0, -5 * r, -5 * r), Vec3(10 * r, 5 * r, 5 * r)),
                testing::undamped(), testing::with_safety(0.01));
  const auto gap = [](const System& s) { return s.particles().position[0].x() - kCoarseRadius; };
  const auto speed = [](const System& s) { return s.particles().velocity[0].x(); };
  const Impact impact = measure_impact(system, gap, speed);

  // k = k_i k_w / (k_i + k_w) with k_w = 1e7 N/m (PHYSICS.md); m_eff = m.
  const double k = series_stiffness(system.stiffness(0), system.material().wall_stiffness);
  const double expected = std::numbers::pi * std::sqrt(system.mass(0) / k);
  EXPECT_NEAR(impact.duration / expected, 1.0, 1e-3);
  EXPECT_NEAR(-impact.speed_out / impact.speed_in, 1.0, 1e-3);
  // The reaction was felt by the wall while in contact and is gone after.
  system.step();
  EXPECT_EQ(system.walls().normal_force[0], 0.0);
}

// The other reading of Table 2's stiffness (PHYSICS.md): the contact, not
// the ball, carries k0 r, with r the harmonic mean radius for unequal balls,
// and a wall contact is the wall's 1e7 N/m itself.
Material contact_property_reading() {
  Material m = testing::undamped();
  m.stiffness_reading = StiffnessReading::contact_property;
  return m;
}

TEST(Collision, ContactPropertyReadingGivesUnequalSpheresK0TimesTheHarmonicMeanRadius) {
  const double r1 = kCoarseRadius, r2 = kCoarseRadius / 3, v0 = 0.01;
  ParticleSet ps;
  ps.add(Vec3(-r1 - 1e-7, 0, 0), r1, Fraction::coarse);
  ps.add(Vec3(r2 + 1e-7, 0, 0), r2, Fraction::fine);
  ps.velocity[0] = Vec3(v0, 0, 0);
  ps.velocity[1] = Vec3(-v0, 0, 0);
  const double box = 10 * r1;
  System system(ps, make_box_walls(Vec3::Constant(-box), Vec3::Constant(box)), contact_property_reading(),
                testing::with_safety(0.01));
  const auto gap = [r1, r2](const System& s) {
    return (s.particles().position[1] - s.particles().position[0]).norm() - r1 - r2;
  };
  const auto speed = [](const System& s) {
    return s.particles().velocity[0].x() - s.particles().velocity[1].x();
  };
  const Impact impact = measure_impact(system, gap, speed);

  const double k0 = system.material().stiffness_per_radius;
  const double kn = k0 * 2 * r1 * r2 / (r1 + r2);
  const double m_eff = system.mass(0) * system.mass(1) / (system.mass(0) + system.mass(1));
  EXPECT_NEAR(impact.duration / (std::numbers::pi * std::sqrt(m_eff / kn)), 1.0, 1e-3);
  EXPECT_NEAR(-impact.speed_out / impact.speed_in, 1.0, 1e-3);
}

TEST(Collision, ContactPropertyReadingGivesAWallContactTheWallStiffness) {
  const double r = kCoarseRadius, v0 = 0.01;
  ParticleSet ps;
  ps.add(Vec3(r + 1e-7, 0, 0), r, Fraction::coarse);
  ps.velocity[0] = Vec3(-v0, 0, 0);
  System system(ps, make_box_walls(Vec3(0, -5 * r, -5 * r), Vec3(10 * r, 5 * r, 5 * r)),
                contact_property_reading(), testing::with_safety(0.01));
  const auto gap = [](const System& s) { return s.particles().position[0].x() - kCoarseRadius; };
  const auto speed = [](const System& s) { return s.particles().velocity[0].x(); };
  const Impact impact = measure_impact(system, gap, speed);

  const double k_w = system.material().wall_stiffness;
  EXPECT_NEAR(impact.duration / (std::numbers::pi * std::sqrt(system.mass(0) / k_w)), 1.0, 1e-3);
  EXPECT_NEAR(-impact.speed_out / impact.speed_in, 1.0, 1e-3);
  // The time step follows the stiffest contact, here the wall's.
  EXPECT_DOUBLE_EQ(system.critical_timestep(), std::sqrt(system.mass(0) / k_w));
}

TEST(Collision, DampedSphereBetweenWallsComesToRest) {
  // A sphere squeezed between two walls is a mass on two springs; local
  // damping with alpha = 0.7 must bring it to rest at the centre.
  const double r = kCoarseRadius;
  ParticleSet ps;
  ps.add(Vec3(0.005 * r, 0, 0), r, Fraction::coarse);
  ps.velocity[0] = Vec3(0.05, 0, 0);
  Material m;
  m.damping = 0.7;
  const double half = 0.99 * r;  // both walls pressed 1 % of r into it
  System system(ps, make_box_walls(Vec3(-half, -2 * r, -2 * r), Vec3(half, 2 * r, 2 * r)), m,
                testing::with_safety(0.2));
  const double initial = 0.5 * system.mass(0) * 0.05 * 0.05;
  system.run(3000);
  const double ke = 0.5 * system.mass(0) * system.particles().velocity[0].squaredNorm();
  EXPECT_LT(ke, 1e-12 * initial);
  EXPECT_NEAR(system.particles().position[0].x(), 0.0, 1e-6 * r);
}

}  // namespace
}  // namespace triax::dem
