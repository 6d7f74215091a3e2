#include "fit/fines_groups.hpp"

#include <algorithm>

namespace triax::fit {

std::vector<Peak> sorted_peaks(std::vector<Peak> peaks) {
  std::stable_sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    if (a.fines_content != b.fines_content) return a.fines_content < b.fines_content;
    return a.confining_pressure_kpa < b.confining_pressure_kpa;
  });
  return peaks;
}

std::vector<FinesGroup> group_by_fines_content(const std::vector<Peak>& sorted, double tolerance) {
  std::vector<FinesGroup> groups;
  double first = 0.0;
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    if (groups.empty() || sorted[k].fines_content - first > tolerance) {
      groups.emplace_back();
      first = sorted[k].fines_content;
    }
    groups.back().members.push_back(k);
  }
  for (FinesGroup& g : groups) {
    double sum = 0.0;
    for (std::size_t k : g.members) sum += sorted[k].fines_content;
    g.fines_content = sum / static_cast<double>(g.members.size());
  }
  return groups;
}

}  // namespace triax::fit
