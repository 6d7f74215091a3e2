#include "analysis/subnetworks.hpp"

#include <cmath>

#include "dem/contact_visitors.hpp"
#include "dem/linear_contact.hpp"

namespace triax::analysis {

const char* subnetwork_name(Subnetwork k) {
  switch (k) {
    case Subnetwork::coarse_coarse: return "cc";
    case Subnetwork::coarse_fine: return "cf";
    case Subnetwork::fine_fine: return "ff";
    case Subnetwork::walls: return "walls";
  }
  return "?";
}

Subnetwork ball_ball_subnetwork(dem::Fraction a, dem::Fraction b) {
  const bool fa = a == dem::Fraction::fine, fb = b == dem::Fraction::fine;
  if (fa && fb) return Subnetwork::fine_fine;
  if (fa || fb) return Subnetwork::coarse_fine;
  return Subnetwork::coarse_coarse;
}

dem::Mat3 SubnetworkStress::total() const { return ball_ball() + stress[static_cast<int>(Subnetwork::walls)]; }

dem::Mat3 SubnetworkStress::ball_ball() const {
  return stress[static_cast<int>(Subnetwork::coarse_coarse)] + stress[static_cast<int>(Subnetwork::coarse_fine)] +
         stress[static_cast<int>(Subnetwork::fine_fine)];
}

SubnetworkStress subnetwork_stress(const dem::System& system) {
  SubnetworkStress out;
  for (auto& m : out.stress) m.setZero();
  const dem::ParticleSet& ps = system.particles();
  dem::for_each_touching_pair(system, [&](const dem::TouchingPair& t) {
    const int kind = static_cast<int>(ball_ball_subnetwork(ps.fraction[t.pair.i], ps.fraction[t.pair.j]));
    out.stress[kind] += dem::contact_force(system, t) * t.branch.transpose();
    ++out.contacts[kind];
  });
  const int w_kind = static_cast<int>(Subnetwork::walls);
  dem::for_each_wall_contact(system, [&](std::size_t p, int w, double overlap) {
    // Normal force times the branch from the centre to the foot on the
    // wall plane (smooth walls: no tangential force).
    const int a = dem::wall_axis(w);
    out.stress[w_kind](a, a) += dem::normal_force(system.wall_contact_stiffness(p), overlap) * (ps.radius[p] - overlap);
    ++out.contacts[w_kind];
  });
  const double volume = system.walls().volume();
  for (auto& m : out.stress) m /= volume;
  return out;
}

double von_mises_deviator(const dem::Mat3& sigma) {
  const dem::Mat3 s = sigma - sigma.trace() / 3.0 * dem::Mat3::Identity();
  return std::sqrt(1.5 * (s.array() * s.array()).sum());
}

double axial_deviator(const dem::Mat3& sigma) { return sigma(2, 2) - 0.5 * (sigma(0, 0) + sigma(1, 1)); }

std::array<SubnetworkRatio, kSubnetworkCount> subnetwork_stress_ratios(const SubnetworkStress& s, double p) {
  std::array<SubnetworkRatio, kSubnetworkCount> out{};
  if (p == 0.0) return out;
  for (int k = 0; k < kSubnetworkCount; ++k) {
    out[k].von_mises = von_mises_deviator(s.stress[k]) / p;
    out[k].axial = axial_deviator(s.stress[k]) / p;
  }
  return out;
}

}  // namespace triax::analysis
