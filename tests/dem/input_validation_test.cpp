// Non-physical input is refused with the quantity and its allowed range.
#include <gtest/gtest.h>

#include <string>

#include "core/input_error.hpp"
#include "test_systems.hpp"

namespace triax::dem {
namespace {

std::string refusal(ParticleSet ps, const Material& m, const Numerics& n) {
  try {
    System s(ps, make_box_walls(Vec3::Zero(), Vec3::Constant(1e-3)), m, n);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

ParticleSet one(double r = 1e-4, Vec3 x = Vec3::Constant(5e-4)) {
  ParticleSet ps;
  ps.add(x, r, Fraction::coarse);
  return ps;
}

TEST(InputValidation, RefusesNonPhysicalParameters) {
  Material m;
  Numerics n;
  EXPECT_NE(refusal(one(-1e-4), m, n).find("radius = -0.0001 m is outside the allowed range (0, inf)"),
            std::string::npos);
  m.friction = -0.1;
  EXPECT_NE(refusal(one(), m, n).find("friction coefficient = -0.1 is outside the allowed range [0, inf)"),
            std::string::npos);
  m = Material{};
  m.damping = 1.0;
  EXPECT_NE(refusal(one(), m, n).find("damping coefficient = 1 is outside the allowed range [0, 1)"),
            std::string::npos);
  m = Material{};
  n.timestep_safety = 1.5;
  EXPECT_NE(refusal(one(), m, n).find("time step safety factor = 1.5 is outside the allowed range (0, 1]"),
            std::string::npos);
  n = Numerics{};
  EXPECT_NE(refusal(one(1e-4, Vec3(2e-3, 5e-4, 5e-4)), m, n)
                .find("centre coordinate x = 0.002 m is outside the walls, allowed range (0, 0.001)"),
            std::string::npos);
  EXPECT_EQ(refusal(one(), m, n), "");
}

TEST(InputValidation, RefusesRepeatedOrNegativeIds) {
  ParticleSet ps = one();
  ps.add(Vec3::Constant(2e-4), 1e-4, Fraction::coarse);
  ps.id = {3, 3};
  EXPECT_EQ(refusal(ps, Material{}, Numerics{}),
            "particles: the id list gives id 3 to two particles; ids must be unique");
  ps.id = {3, -1};
  EXPECT_EQ(refusal(ps, Material{}, Numerics{}),
            "particles: the id list holds -1, outside the allowed range [0, 2^63)");
  ps.id = {7, 3};  // any distinct ids, in any order
  EXPECT_EQ(refusal(ps, Material{}, Numerics{}), "");
}

}  // namespace
}  // namespace triax::dem
