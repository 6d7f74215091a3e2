#include "report/figure.hpp"

#include <algorithm>

namespace triax::report {

std::size_t Figure::series_in_panel(std::size_t k) const {
  return static_cast<std::size_t>(
      std::count_if(series.begin(), series.end(), [k](const Series& s) { return s.panel == k; }));
}

}  // namespace triax::report
