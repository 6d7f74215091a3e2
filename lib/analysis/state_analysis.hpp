#pragma once
// Everything triax-micro reports about one specimen state (PHYSICS.md,
// Measurements and Sub-networks; study Figs. 5-9, 14, 15): the fabric
// (coordination of every particle and its distribution, rattlers, void
// ratios) and the stresses (walls, the full contact tensor, the ball-ball
// part, and the CC/CF/FF/W sub-networks with eta^k in both forms).
#include <array>
#include <cstdint>
#include <vector>

#include "analysis/rattlers.hpp"
#include "analysis/subnetworks.hpp"
#include "dem/measurements.hpp"
#include "dem/system.hpp"

namespace triax::analysis {

// Particles by coordination number: coarse[z] and fine[z] particles have
// z contacts (walls included), z = 0 .. the largest found.
struct CoordinationHistogram {
  std::vector<std::int64_t> coarse, fine;
  std::size_t size() const { return coarse.size(); }
};
CoordinationHistogram coordination_histogram(const std::vector<std::int32_t>& coordination,
                                             const std::vector<dem::Fraction>& fraction);

struct StateAnalysis {
  std::vector<std::int32_t> coordination;  // per particle, walls included
  std::vector<std::uint8_t> rattler;       // per particle, 1 = rattler by the rule
  CoordinationHistogram histogram;
  SkeletonSummary skeleton;
  dem::FractionCensus census;

  dem::StressInvariants walls;       // from the walls' measured stresses (s_a = z)
  dem::ContactStress contact_stress; // Love-Weber: total (with the wall term), ball-ball, ball-wall
  dem::StressInvariants contacts;    // of contact_stress.total
  dem::StressInvariants ball_ball;   // of contact_stress.ball_ball
  SubnetworkStress subnetworks;      // CC, CF, FF, W; they sum to contact_stress.total
  std::array<SubnetworkRatio, kSubnetworkCount> ratios;  // eta^k with p = contacts.p
};

StateAnalysis analyse_state(const dem::System& system, const RattlerRule& rule);

}  // namespace triax::analysis
