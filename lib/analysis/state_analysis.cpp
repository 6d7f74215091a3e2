#include "analysis/state_analysis.hpp"

#include <algorithm>
#include <stdexcept>

namespace triax::analysis {

CoordinationHistogram coordination_histogram(const std::vector<std::int32_t>& coordination,
                                             const std::vector<dem::Fraction>& fraction) {
  if (coordination.size() != fraction.size())
    throw std::invalid_argument("coordination_histogram: one fraction per particle");
  const std::int32_t largest =
      coordination.empty() ? -1 : *std::max_element(coordination.begin(), coordination.end());
  CoordinationHistogram h;
  h.coarse.assign(static_cast<std::size_t>(largest + 1), 0);
  h.fine.assign(static_cast<std::size_t>(largest + 1), 0);
  for (std::size_t p = 0; p < coordination.size(); ++p) {
    auto& counts = fraction[p] == dem::Fraction::fine ? h.fine : h.coarse;
    ++counts[static_cast<std::size_t>(coordination[p])];
  }
  return h;
}

StateAnalysis analyse_state(const dem::System& system, const RattlerRule& rule) {
  StateAnalysis a;
  a.coordination = dem::coordination_numbers(system);
  a.rattler = rattlers(system, rule);
  a.histogram = coordination_histogram(a.coordination, system.particles().fraction);
  a.skeleton = skeleton_summary(system, a.rattler);
  a.census = dem::fraction_census(system.particles());
  a.walls = dem::wall_invariants(system.walls());
  a.contact_stress = dem::contact_stress(system);
  a.contacts = dem::invariants(a.contact_stress.total);
  a.ball_ball = dem::invariants(a.contact_stress.ball_ball);
  a.subnetworks = subnetwork_stress(system);
  a.ratios = subnetwork_stress_ratios(a.subnetworks, a.contacts.p);
  return a;
}

}  // namespace triax::analysis
