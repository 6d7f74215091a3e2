// Sub-network stresses (PHYSICS.md, Sub-networks): one contact of each kind
// by hand, a random binary packing against a brute-force evaluation over
// all particle pairs, and the closure of the four networks on the total.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "analysis/state_analysis.hpp"
#include "dem/linear_contact.hpp"
#include "protocols/isotropic_compression.hpp"
#include "protocols/specimen.hpp"

namespace triax::analysis {
namespace {

using dem::Mat3;
using dem::Vec3;

// A binary packing (f_c = 0.3, size ratio 2: every kind of contact
// occurs) compressed frictionless to 100 kPa, then sheared a little with
// mu = 0.5 so that contacts carry stored tangential forces.
dem::System binary_packing() {
  protocols::SpecimenSpec spec;
  spec.fines_content = 0.3;
  spec.size_ratio = 2.0;
  spec.coarse_count = 40;
  spec.seed = 3;
  const protocols::PlacedSpecimen placed = protocols::place_random(spec);
  dem::Material frictionless;
  frictionless.friction = 0.0;
  dem::System system(placed.particles, placed.walls, frictionless, dem::Numerics{});
  protocols::CompressionSettings c;
  c.target_stress = 100e3;
  c.unbalanced_limit = 1e-2;
  c.max_steps = 30000;
  protocols::compress_isotropically(system, c);
  system.set_friction(0.5);
  system.walls().control[4].servo = system.walls().control[5].servo = false;
  system.walls().velocity[4] = 0.01;
  system.walls().velocity[5] = -0.01;
  system.run(1000);
  return system;
}

double max_abs(const dem::Mat3& m) { return m.cwiseAbs().maxCoeff(); }

TEST(Subnetworks, HandBuiltContactsGiveTheirOwnTensors) {
  // One contact of each kind in a 1 mm box; expected sigma^k = f (x) d / V
  // computed by hand from the linear law (kn = series k0 r_i, k0 r_j).
  const double rc = 0.108e-3, rf = rc / 4, V = 1e-9;
  const dem::Material m;  // k0 = 400 MPa, k_w = 1e7 N/m
  const double k0 = m.stiffness_per_radius;
  const double d1 = 2e-6, d2 = 1e-6, d3 = 3e-6, d4 = 1e-6;  // overlaps, m
  const double L1 = rc + rf - d1, L2 = 2 * rf - d2, L3 = 2 * rc - d3;
  const Vec3 n3 = Vec3(0, 1, 1).normalized();
  dem::ParticleSet ps;
  const Vec3 a(0.3e-3, 0.3e-3, 0.3e-3), c(0.7e-3, 0.3e-3, 0.3e-3), e(0.3e-3, 0.5e-3, 0.7e-3);
  ps.add(a, rc, dem::Fraction::coarse);                     // 0
  ps.add(a + Vec3(0, 0, L1), rf, dem::Fraction::fine);      // 1: CF with 0 along z
  ps.add(c, rf, dem::Fraction::fine);                       // 2
  ps.add(c + Vec3(L2, 0, 0), rf, dem::Fraction::fine);      // 3: FF with 2 along x
  ps.add(e, rc, dem::Fraction::coarse);                     // 4
  ps.add(e + L3 * n3, rc, dem::Fraction::coarse);           // 5: CC with 4 along (0, 1, 1)
  ps.add(Vec3(rc - d4, 0.5e-3, 0.3e-3), rc, dem::Fraction::coarse);  // 6: on wall x-
  dem::SystemState s;
  s.particles = ps;
  s.walls = dem::make_box_walls(Vec3::Zero(), Vec3::Constant(1e-3));
  s.material = m;
  const double fs = 1e-4;  // stored tangential force on 1, along x (normal to the z contact), N
  s.history_pairs = {{0, 1}};
  s.history_shear_force = {Vec3(fs, 0, 0)};
  const dem::System system(s);

  const SubnetworkStress sub = subnetwork_stress(system);
  const auto series = [](double x, double y) { return x * y / (x + y); };
  Mat3 cf = Mat3::Zero(), ff = Mat3::Zero(), cc = Mat3::Zero(), w = Mat3::Zero();
  cf(2, 2) = series(k0 * rc, k0 * rf) * d1 * L1 / V;
  cf(0, 2) = fs * L1 / V;  // f (x) d: the force's x with the branch's z
  ff(0, 0) = series(k0 * rf, k0 * rf) * d2 * L2 / V;
  cc = series(k0 * rc, k0 * rc) * d3 * L3 * n3 * n3.transpose() / V;
  w(0, 0) = series(k0 * rc, m.wall_stiffness) * d4 * (rc - d4) / V;
  const double tol = 1e-9 * max_abs(cf);
  EXPECT_LT(max_abs(sub[Subnetwork::coarse_fine] - cf), tol);
  EXPECT_LT(max_abs(sub[Subnetwork::fine_fine] - ff), tol);
  EXPECT_LT(max_abs(sub[Subnetwork::coarse_coarse] - cc), tol);
  EXPECT_LT(max_abs(sub[Subnetwork::walls] - w), tol);
  for (int k = 0; k < kSubnetworkCount; ++k) EXPECT_EQ(sub.contacts[k], 1) << k;
  const dem::ContactStress total = dem::contact_stress(system);
  EXPECT_LT(max_abs(sub.total() - total.total), 1e-12 * max_abs(total.total));

  // Both q forms by hand for FF (only sigma_xx = a): von Mises sqrt(3/2 s:s) = a,
  // axial deviator 0 - a / 2; eta^k divides by the whole specimen's p.
  const double p = total.total.trace() / 3.0;
  const auto ratios = subnetwork_stress_ratios(sub, p);
  const auto& eta_ff = ratios[static_cast<int>(Subnetwork::fine_fine)];
  EXPECT_NEAR(eta_ff.von_mises, ff(0, 0) / p, 1e-9 * ff(0, 0) / p);
  EXPECT_NEAR(eta_ff.axial, -0.5 * ff(0, 0) / p, 1e-9 * ff(0, 0) / p);
  double axial_sum = 0.0;
  for (const auto& r : ratios) axial_sum += r.axial;
  EXPECT_NEAR(axial_sum, dem::invariants(total.total).stress_ratio, 1e-12);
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

  for (int k = 0; k < kSubnetworkCount; ++k) ASSERT_GT(count[k], 0) << k;
  bool sheared = false;
  for (const Vec3& f : system.contacts().shear_force) sheared |= f.norm() > 0;
  ASSERT_TRUE(sheared);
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
