#pragma once
// Rattlers and the skeleton void ratio (PHYSICS.md, Measurements; study
// Eq. 5): a rattler has fewer than 4 contacts (walls included) and carries
// no load, so the skeleton counts its volume as void.
#include <cstdint>
#include <vector>

#include "dem/system.hpp"

namespace triax::analysis {

// Which particles are rattlers.
//   single pass (the study's): coordination < min_contacts;
//   iterative: remove those, recount every particle's contacts with the
//     particles left (walls always count), and repeat until none is below
//     min_contacts. What remains is the graph's min_contacts-core, which
//     does not depend on the order of removal.
struct RattlerRule {
  int min_contacts = 4;
  bool iterative = false;
};

// 1 where coordination[p] < min_contacts (the single-pass rule).
std::vector<std::uint8_t> rattlers(const std::vector<std::int32_t>& coordination, int min_contacts = 4);

// The rule applied to the contacts touching now.
std::vector<std::uint8_t> rattlers(const dem::System& system, const RattlerRule& rule);

struct SkeletonSummary {
  double void_ratio = 0.0;              // e = V_v / V_s
  double skeleton_void_ratio = 0.0;     // e* = (V_v + V_r) / (V_s - V_r)
  double mean_coordination = 0.0;       // all particles, walls included
  // Over non-rattlers, counting only their contacts with non-rattlers and
  // walls: the coordination of the load-bearing network.
  double mechanical_coordination = 0.0;
  double rattler_fraction_fines = 0.0;  // rattlers among the fines (0 when no fines)
  double rattler_fraction_coarse = 0.0; // rattlers among the coarse (0 when none)
  double rattler_fraction = 0.0;        // rattlers among all particles
  std::int64_t rattler_count = 0;
};

// The summary for the given rattler flags (one per particle).
SkeletonSummary skeleton_summary(const dem::System& system, const std::vector<std::uint8_t>& rattler);
SkeletonSummary skeleton_summary(const dem::System& system, const RattlerRule& rule = {});

}  // namespace triax::analysis
