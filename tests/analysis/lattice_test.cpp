// Fabric and stress of hand-built lattices with known answers: a simple
// cubic and a face-centred cubic block pressed by the walls, with contact
// forces that follow from the overlaps alone (and, for the SC block, given
// shear forces), so coordination numbers, void ratios and the Love-Weber
// tensor can be written down by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <tuple>

#include "analysis/state_analysis.hpp"
#include "dem/linear_contact.hpp"

namespace triax::analysis {
namespace {

using dem::Vec3;

constexpr double kR = 0.108e-3;  // the study's coarse radius

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

// An n^3 simple cubic block with ball-ball overlap d_bb; the walls are
// placed so that every ball-wall contact carries the same force as a
// ball-ball one (overlap d_w = kn_bb d_bb / kn_bw), which makes the block
// an equilibrium state with one force f on every contact.
struct SimpleCubicBlock {
  int n;
  double spacing, wall_overlap, side, force;
  dem::SystemState state;

  explicit SimpleCubicBlock(int n_, double d_bb = 1e-3 * kR) : n(n_) {
    const dem::Material m;
    const double k = m.stiffness_per_radius * kR;
    const double kn_bb = dem::series_stiffness(k, k), kn_bw = dem::series_stiffness(k, m.wall_stiffness);
    force = kn_bb * d_bb;
    wall_overlap = force / kn_bw;
    spacing = 2 * kR - d_bb;
    side = (n - 1) * spacing + 2 * (kR - wall_overlap);
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
          state.particles.add(Vec3(x, y, z) * spacing + Vec3::Constant(kR - wall_overlap), kR, dem::Fraction::coarse);
    state.walls = dem::make_box_walls(Vec3::Zero(), Vec3::Constant(side));
    state.material = m;
  }
  int index(int x, int y, int z) const { return (z * n + y) * n + x; }
};

TEST(Lattice, SimpleCubicCoordinationVoidRatioAndStress) {
  const SimpleCubicBlock block(4);
  const dem::System system(block.state);
  const StateAnalysis a = analyse_state(system, {});

  // Every particle has 6 contacts: its lattice neighbours plus a wall for
  // each missing one.
  for (std::size_t p = 0; p < a.coordination.size(); ++p) ASSERT_EQ(a.coordination[p], 6) << p;
  ASSERT_EQ(a.histogram.size(), 7u);
  EXPECT_EQ(a.histogram.coarse[6], 64);
  EXPECT_EQ(a.skeleton.rattler_count, 0);
  EXPECT_DOUBLE_EQ(a.skeleton.mean_coordination, 6.0);
  EXPECT_DOUBLE_EQ(a.skeleton.mechanical_coordination, 6.0);

  const double vs = 64 * sphere_volume(kR), volume = std::pow(block.side, 3);
  EXPECT_NEAR(a.skeleton.void_ratio, volume / vs - 1, 1e-12);
  EXPECT_NEAR(a.skeleton.skeleton_void_ratio, a.skeleton.void_ratio, 1e-15);
  // Slight overlaps: close to the textbook 6/pi - 1 = 0.9099 of touching spheres.
  EXPECT_NEAR(a.skeleton.void_ratio, 6 / std::numbers::pi - 1, 5e-3);

  // Along x: n^2 rows, each with n - 1 ball contacts (lever = spacing) and
  // 2 wall contacts (lever r - d_w), all carrying f: n^2 f side / V =
  // n^2 f / side^2, the walls' force per area. Likewise y and z.
  const int n = block.n;
  const double sigma = n * n * block.force / (block.side * block.side);
  const double ball_ball = n * n * (n - 1) * block.force * block.spacing / volume;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(a.contact_stress.total(i, j), i == j ? sigma : 0.0, 1e-9 * sigma) << i << j;
      EXPECT_NEAR(a.contact_stress.ball_ball(i, j), i == j ? ball_ball : 0.0, 1e-9 * sigma) << i << j;
    }
  EXPECT_NEAR(a.contacts.p, sigma, 1e-9 * sigma);
  EXPECT_NEAR(a.contacts.stress_ratio, 0.0, 1e-9);
  EXPECT_EQ(a.subnetworks.contacts[static_cast<int>(Subnetwork::coarse_coarse)], 3 * n * n * (n - 1));
  EXPECT_EQ(a.subnetworks.contacts[static_cast<int>(Subnetwork::walls)], 6 * n * n);
}

TEST(Lattice, GivenShearForcesEnterTheTensorAsForceTimesBranch) {
  // Stored shear forces tau along y on every contact along x: sigma_yx
  // gains (1/V) sum f_y d_x = n^2 (n - 1) tau spacing / V; sigma_xy none.
  SimpleCubicBlock block(3);
  const int n = block.n;
  const double tau = 0.3 * block.force;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x + 1 < n; ++x) {
        block.state.history_pairs.push_back({block.index(x, y, z), block.index(x + 1, y, z)});
        block.state.history_shear_force.push_back(Vec3(0, tau, 0));
      }
  // The history must be sorted by (i, j).
  std::vector<std::size_t> order(block.state.history_pairs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& p = block.state.history_pairs;
    return std::tie(p[a].i, p[a].j) < std::tie(p[b].i, p[b].j);
  });
  auto pairs = block.state.history_pairs;
  auto forces = block.state.history_shear_force;
  for (std::size_t k = 0; k < order.size(); ++k) {
    block.state.history_pairs[k] = pairs[order[k]];
    block.state.history_shear_force[k] = forces[order[k]];
  }
  const dem::System system(block.state);
  const StateAnalysis a = analyse_state(system, {});
  const double volume = std::pow(block.side, 3);
  const double expected = n * n * (n - 1) * tau * block.spacing / volume;
  const double scale = n * n * block.force / (block.side * block.side);
  EXPECT_NEAR(a.contact_stress.total(1, 0), expected, 1e-9 * scale);
  EXPECT_NEAR(a.contact_stress.total(0, 1), 0.0, 1e-9 * scale);
  EXPECT_NEAR(a.subnetworks[Subnetwork::coarse_coarse](1, 0), expected, 1e-9 * scale);
  // The von Mises form sees the (asymmetric) shear; the axial one does not.
  EXPECT_GT(a.ratios[0].von_mises, 0.1 * expected / a.contacts.p);
  EXPECT_NEAR(a.ratios[0].axial, 0.0, 1e-9);
}

TEST(Lattice, FaceCentredCubicCoordinationAndVoidRatio) {
  // Cells x cells x cells FCC cells of side 2 sqrt(2) r' (r' slightly below
  // the touching distance so that neighbours overlap), walls pressed on
  // the outermost spheres. Expected coordination from the lattice itself:
  // 12 nearest neighbours, and a wall for each face the sphere lies on.
  const int cells = 3;
  const double d = 1e-3 * kR, a = std::sqrt(2.0) * (2 * kR - d);  // cell side: neighbours at a / sqrt(2)
  const double wall_overlap = 1e-3 * kR;
  std::set<std::tuple<int, int, int>> sites;  // in units of a / 2
  for (int x = 0; x <= 2 * cells; ++x)
    for (int y = 0; y <= 2 * cells; ++y)
      for (int z = 0; z <= 2 * cells; ++z)
        if ((x + y + z) % 2 == 0) sites.insert({x, y, z});
  dem::SystemState s;
  for (const auto& [x, y, z] : sites)
    s.particles.add(Vec3(x, y, z) * (a / 2) + Vec3::Constant(kR - wall_overlap), kR, dem::Fraction::coarse);
  const double side = cells * a + 2 * (kR - wall_overlap);
  s.walls = dem::make_box_walls(Vec3::Zero(), Vec3::Constant(side));
  const dem::System system(s);
  const StateAnalysis an = analyse_state(system, {});

  std::size_t p = 0, interior = 0;
  for (const auto& [x, y, z] : sites) {
    int expected = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          if (std::abs(dx) + std::abs(dy) + std::abs(dz) == 2 && sites.count({x + dx, y + dy, z + dz})) ++expected;
    for (const int c : {x, y, z}) expected += (c == 0) + (c == 2 * cells);
    EXPECT_EQ(an.coordination[p], expected) << x << "," << y << "," << z;
    if (x > 0 && y > 0 && z > 0 && x < 2 * cells && y < 2 * cells && z < 2 * cells) {
      EXPECT_EQ(an.coordination[p], 12);
      ++interior;
    }
    ++p;
  }
  EXPECT_GT(interior, 0u);
  const double vs = static_cast<double>(sites.size()) * sphere_volume(kR);
  EXPECT_NEAR(an.skeleton.void_ratio, side * side * side / vs - 1, 1e-12);
  // An infinite FCC packing has e = 1 / 0.7405 - 1 = 0.3504; the finite
  // block's walls add the half-empty boundary layer.
  EXPECT_GT(an.skeleton.void_ratio, 3 * std::sqrt(2.0) / std::numbers::pi - 1);
  EXPECT_EQ(an.skeleton.rattler_count, 0);
}

}  // namespace
}  // namespace triax::analysis
