#include "dem/particles.hpp"

#include <algorithm>

namespace triax::dem {

std::string id_fault(const std::vector<std::int64_t>& id) {
  std::vector<std::int64_t> sorted = id;
  std::sort(sorted.begin(), sorted.end());
  if (!sorted.empty() && sorted.front() < 0)
    return "holds " + std::to_string(sorted.front()) + ", outside the allowed range [0, 2^63)";
  if (const auto twice = std::adjacent_find(sorted.begin(), sorted.end()); twice != sorted.end())
    return "gives id " + std::to_string(*twice) + " to two particles; ids must be unique";
  return {};
}

}  // namespace triax::dem
