// Sub-network stresses of a random binary packing against a brute-force
// evaluation over all particle pairs, and the closure of the four networks
// on the total (PHYSICS.md, Sub-networks).
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <utility>

#include "analysis/state_analysis.hpp"
#include "dem/linear_contact.hpp"

namespace triax::analysis {
namespace {

using dem::Vec3;

// Coarse spheres on a jittered lattice with fines in its holes, stepped a
// little with friction so that contacts carry shear history.
dem::System binary_packing() {
  const double r0 = 0.108e-3;
  const int n = 5;
  std::mt19937_64 rng(42);
  const auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5; };
  dem::ParticleSet ps;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const Vec3 site = Vec3(x, y, z) * 1.96 * r0 + Vec3::Constant(r0);
        ps.add(site + 0.03 * r0 * Vec3(u(), u(), u()), r0 * (1.0 + 0.04 * u()), dem::Fraction::coarse);
        if (x < n - 1 && y < n - 1 && z < n - 1)
          ps.add(site + Vec3::Constant(0.98 * r0) + 0.3 * r0 * Vec3(u(), u(), u()), 0.62 * r0, dem::Fraction::fine);
      }
  for (std::size_t p = 0; p < ps.size(); ++p) ps.velocity[p] = 0.02 * Vec3(u(), u(), u());
  dem::Walls walls = dem::make_box_walls(Vec3::Constant(0.02 * r0), Vec3::Constant((n - 1) * 1.96 * r0 + 1.98 * r0));
  for (int w = 4; w < 6; ++w) walls.velocity[w] = (w == 4 ? 1 : -1) * 0.01;  // shortening along z
  dem::System system(ps, walls, dem::Material{}, dem::Numerics{});
  system.run(300);
  return system;
}

TEST(Subnetworks, MatchBruteForceOverAllPairsAndCloseOnTheTotal) {
  const dem::System system = binary_packing();
  const StateAnalysis a = analyse_state(system, {});
  const dem::ParticleSet& ps = system.particles();
  const dem::SystemState state = system.state();
  std::map<std::pair<int, int>, Vec3> shear;
  for (std::size_t k = 0; k < state.history_pairs.size(); ++k)
    shear[{state.history_pairs[k].i, state.history_pairs[k].j}] = state.history_shear_force[k];

  // Every pair i < j, classified by hand.
  std::array<dem::Mat3, kSubnetworkCount> expected{};
  for (auto& m : expected) m.setZero();
  std::array<std::int64_t, kSubnetworkCount> count{};
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const Vec3 branch = ps.position[j] - ps.position[i];
      const double overlap = ps.radius[i] + ps.radius[j] - branch.norm();
      if (overlap <= 0) continue;
      const int fines = (ps.fraction[i] == dem::Fraction::fine) + (ps.fraction[j] == dem::Fraction::fine);
      const auto it = shear.find({static_cast<int>(i), static_cast<int>(j)});
      const Vec3 fs = it == shear.end() ? Vec3::Zero() : it->second;
      const double kn = dem::series_stiffness(system.stiffness(i), system.stiffness(j));
      expected[fines] += (kn * overlap * branch.normalized() + fs) * branch.transpose();
      ++count[fines];
    }
  const dem::Walls& w = system.walls();
  for (std::size_t p = 0; p < ps.size(); ++p)
    for (int axis = 0; axis < 3; ++axis) {
      const double gaps[2] = {ps.position[p][axis] - w.position[2 * axis], w.position[2 * axis + 1] - ps.position[p][axis]};
      for (const double gap : gaps)
        if (ps.radius[p] - gap > 0) {
          expected[3](axis, axis) += system.wall_contact_stiffness(p) * (ps.radius[p] - gap) * gap;
          ++count[3];
        }
    }
  for (auto& m : expected) m /= w.volume();

  ASSERT_GT(count[0], 0);
  ASSERT_GT(count[1], 0);
  ASSERT_GT(count[3], 0);
  double scale = 0;
  for (const auto& m : expected) scale = std::max(scale, m.cwiseAbs().maxCoeff());
  for (int k = 0; k < kSubnetworkCount; ++k) {
    EXPECT_EQ(a.subnetworks.contacts[k], count[k]) << subnetwork_name(static_cast<Subnetwork>(k));
    EXPECT_LT((a.subnetworks.stress[k] - expected[k]).cwiseAbs().maxCoeff(), 1e-12 * scale) << k;
  }
  // Closure: the four tensors sum to the full Love-Weber tensor, and the
  // axial-deviator eta^k to the total's eta; von Mises does not in general.
  EXPECT_LT((a.subnetworks.total() - a.contact_stress.total).cwiseAbs().maxCoeff(), 1e-12 * scale);
  EXPECT_LT((a.subnetworks.ball_ball() - a.contact_stress.ball_ball).cwiseAbs().maxCoeff(), 1e-12 * scale);
  double axial = 0, von_mises = 0;
  for (const auto& r : a.ratios) {
    axial += r.axial;
    von_mises += r.von_mises;
  }
  EXPECT_NEAR(axial, a.contacts.stress_ratio, 1e-12);
  EXPECT_GT(std::abs(von_mises - a.contacts.stress_ratio), 1e-6);
  // eta^k uses the whole specimen's p.
  EXPECT_NEAR(a.ratios[0].axial, axial_deviator(a.subnetworks.stress[0]) / a.contacts.p, 1e-12);
}

TEST(Subnetworks, CoordinationHistogramCountsEveryParticleOnce) {
  const dem::System system = binary_packing();
  const StateAnalysis a = analyse_state(system, {});
  std::int64_t coarse = 0, fine = 0, contacts = 0;
  for (std::size_t z = 0; z < a.histogram.size(); ++z) {
    coarse += a.histogram.coarse[z];
    fine += a.histogram.fine[z];
    contacts += static_cast<std::int64_t>(z) * (a.histogram.coarse[z] + a.histogram.fine[z]);
  }
  EXPECT_EQ(coarse, a.census.coarse);
  EXPECT_EQ(fine, a.census.fine);
  // Sum of coordination = 2 M_bb + M_bw.
  const auto& m = a.subnetworks.contacts;
  EXPECT_EQ(contacts, 2 * (m[0] + m[1] + m[2]) + m[3]);
}

}  // namespace
}  // namespace triax::analysis
