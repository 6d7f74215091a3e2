// Rattlers and the skeleton void ratio on a hand-built configuration.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "analysis/rattlers.hpp"
#include "dem/measurements.hpp"

namespace triax::analysis {
namespace {

TEST(Rattlers, FineParticleInALatticeVoidIsARattler) {
  // A 3x3x3 simple cubic lattice of coarse spheres, overlapping slightly and
  // pressed by the walls, plus one fine sphere at the centre of a cubic
  // void: the void's inscribed radius is (sqrt(3) - 1) r, so a fine sphere
  // of r / 4 touches nothing (coordination 0) and every coarse one has 6.
  const double r = 0.108e-3, d = 1e-3 * r, s = 2 * r - d;
  dem::ParticleSet ps;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) ps.add(dem::Vec3(x, y, z) * s + dem::Vec3::Constant(r), r, dem::Fraction::coarse);
  ps.add(dem::Vec3::Constant(r + 0.5 * s), r / 4, dem::Fraction::fine);
  const double lo = 0.5 * d, hi = 2 * s + 2 * r - 0.5 * d;
  const dem::System system(ps, dem::make_box_walls(dem::Vec3::Constant(lo), dem::Vec3::Constant(hi)),
                           dem::Material{}, dem::Numerics{});

  const auto z = dem::coordination_numbers(system);
  const auto flags = rattlers(z);
  for (int p = 0; p < 27; ++p) EXPECT_EQ(z[p], 6) << p;
  EXPECT_EQ(z[27], 0);
  EXPECT_EQ(flags[27], 1);

  const SkeletonSummary summary = skeleton_summary(system);
  // e* = (V_v + V_r) / (V_s - V_r) (study Eq. 5), computed by hand.
  const double vc = 4.0 / 3.0 * std::numbers::pi * r * r * r, vf = vc / 64;
  const double volume = (hi - lo) * (hi - lo) * (hi - lo);
  const double vs = 27 * vc + vf, vv = volume - vs;
  EXPECT_NEAR(summary.void_ratio, vv / vs, 1e-12);
  EXPECT_NEAR(summary.skeleton_void_ratio, (vv + vf) / (vs - vf), 1e-12);
  EXPECT_DOUBLE_EQ(summary.rattler_fraction_fines, 1.0);
  EXPECT_DOUBLE_EQ(summary.mechanical_coordination, 6.0);
  EXPECT_NEAR(summary.mean_coordination, 27.0 * 6 / 28, 1e-12);
}

// A tetrahedral cluster floating in the middle of the box: a centre
// sphere touching four others, each of which touches only the centre.
dem::System floating_cluster() {
  const double r = 0.108e-3, d = 1e-3 * r, reach = 2 * r - d;
  dem::ParticleSet ps;
  const dem::Vec3 centre = dem::Vec3::Constant(10 * r);
  ps.add(centre, r, dem::Fraction::coarse);
  for (const dem::Vec3& v : {dem::Vec3(1, 1, 1), dem::Vec3(1, -1, -1), dem::Vec3(-1, 1, -1), dem::Vec3(-1, -1, 1)})
    ps.add(centre + reach * v.normalized(), r, dem::Fraction::fine);
  return dem::System(ps, dem::make_box_walls(dem::Vec3::Zero(), dem::Vec3::Constant(20 * r)), dem::Material{},
                     dem::Numerics{});
}

TEST(Rattlers, IterativeRuleAlsoRemovesWhatOnlyRattlersHeld) {
  const dem::System system = floating_cluster();
  const auto z = dem::coordination_numbers(system);
  ASSERT_EQ(z, (std::vector<std::int32_t>{4, 1, 1, 1, 1}));
  // Single pass: the centre keeps its 4 contacts; iterative: they were all
  // with rattlers, so it goes too.
  EXPECT_EQ(rattlers(system, RattlerRule{4, false}), (std::vector<std::uint8_t>{0, 1, 1, 1, 1}));
  EXPECT_EQ(rattlers(system, RattlerRule{4, true}), (std::vector<std::uint8_t>{1, 1, 1, 1, 1}));
  // The study's alternative threshold (CN <= 1): nobody goes under 2 ... and
  // with 2 the leaves go, then the centre.
  EXPECT_EQ(rattlers(system, RattlerRule{1, true}), (std::vector<std::uint8_t>{0, 0, 0, 0, 0}));
  EXPECT_EQ(rattlers(system, RattlerRule{2, true}), (std::vector<std::uint8_t>{1, 1, 1, 1, 1}));

  const SkeletonSummary single = skeleton_summary(system, RattlerRule{4, false});
  // The centre's contacts are all with rattlers: none is mechanical.
  EXPECT_DOUBLE_EQ(single.mechanical_coordination, 0.0);
  EXPECT_DOUBLE_EQ(single.rattler_fraction_fines, 1.0);
  EXPECT_DOUBLE_EQ(single.rattler_fraction_coarse, 0.0);
  EXPECT_EQ(single.rattler_count, 4);
  EXPECT_DOUBLE_EQ(skeleton_summary(system, RattlerRule{4, true}).rattler_fraction_coarse, 1.0);
}

TEST(Rattlers, IterativeRuleKeepsAFullyLoadedLattice) {
  // Pressed simple cubic lattice: every sphere has 6 contacts (walls
  // included); removing nobody is the fixed point.
  const double r = 0.108e-3, d = 1e-3 * r, s = 2 * r - d;
  dem::ParticleSet ps;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 3; ++x) ps.add(dem::Vec3(x, y, z) * s + dem::Vec3::Constant(r), r, dem::Fraction::coarse);
  const dem::System system(ps, dem::make_box_walls(dem::Vec3::Constant(0.5 * d), dem::Vec3::Constant(2 * s + 2 * r - 0.5 * d)),
                           dem::Material{}, dem::Numerics{});
  const auto flags = rattlers(system, RattlerRule{4, true});
  EXPECT_EQ(std::count(flags.begin(), flags.end(), 1), 0);
  // With 7 required, everyone is a rattler, and peeling agrees.
  const auto all = rattlers(system, RattlerRule{7, true});
  EXPECT_EQ(std::count(all.begin(), all.end(), 1), 27);
}

}  // namespace
}  // namespace triax::analysis
