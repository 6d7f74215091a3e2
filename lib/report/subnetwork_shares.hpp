#pragma once
// The sub-network stress ratios at a test's peak in the paper's own form
// (study Eqs. 6-8, PHYSICS.md "Sub-networks"): eta^k = q^k / p with q^k
// the von Mises deviator sqrt(3/2 s^k : s^k) of the C-C, C-F or F-F
// network's stress and p the whole specimen's. The paper takes the three
// to sum to the total and quotes a network's "proportion of the total
// strength contribution": here eta^k over the three's sum. (The von Mises
// forms do not sum exactly; the axial-deviator columns of /history, with
// the walls' network, do: Fig. 14 draws those.)
#include <cstddef>
#include <string>
#include <vector>

#include "report/study_inputs.hpp"

namespace triax::report {

// The index of the value of `axial_strain` nearest `strain` (the first of
// equals; 0 for an empty list).
std::size_t nearest_row(const std::vector<double>& axial_strain, double strain);

// The /history row nearest the test's peak axial strain.
std::size_t peak_row(const ShearRun& s);

struct SubnetworkShares {
  double cc = 0, cf = 0, ff = 0;  // eta^k, von Mises form, at the peak

  double sum() const { return cc + cf + ff; }
  // "cc", "cf" or "ff"; throws std::invalid_argument otherwise.
  double ratio(const std::string& network) const;
  double share(const std::string& network) const { return ratio(network) / sum(); }
};

// At the peak row of a test with a non-empty /history that has the
// stress_ratio_{cc,cf,ff}_von_mises columns (NamedTable throws otherwise).
SubnetworkShares paper_subnetwork_ratios(const ShearRun& s);

}  // namespace triax::report
