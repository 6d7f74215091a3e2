#include "report/subnetwork_shares.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace triax::report {

std::size_t nearest_row(const std::vector<double>& axial_strain, double strain) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < axial_strain.size(); ++i)
    if (std::abs(axial_strain[i] - strain) < std::abs(axial_strain[best] - strain)) best = i;
  return best;
}

std::size_t peak_row(const ShearRun& s) { return nearest_row(s.history.column("axial_strain"), s.peak_axial_strain); }

double SubnetworkShares::ratio(const std::string& network) const {
  if (network == "cc") return cc;
  if (network == "cf") return cf;
  if (network == "ff") return ff;
  throw std::invalid_argument("unknown sub-network '" + network + "' (expected cc, cf or ff)");
}

SubnetworkShares paper_subnetwork_ratios(const ShearRun& s) {
  const std::size_t row = peak_row(s);
  const auto at = [&](const char* column) { return s.history.column(column).at(row); };
  return {at("stress_ratio_cc_von_mises"), at("stress_ratio_cf_von_mises"), at("stress_ratio_ff_von_mises")};
}

}  // namespace triax::report
