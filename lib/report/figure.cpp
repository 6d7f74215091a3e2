#include "report/figure.hpp"

#include <algorithm>
#include <utility>

namespace triax::report {

Series make_series(std::string title, Series::Style style, std::vector<double> x, std::vector<double> y,
                   std::size_t panel, std::string colour_key) {
  Series s;
  s.title = std::move(title);
  s.style = style;
  s.x = std::move(x);
  s.y = std::move(y);
  s.panel = panel;
  s.colour_key = std::move(colour_key);
  return s;
}

std::size_t Figure::series_in_panel(std::size_t k) const {
  return static_cast<std::size_t>(
      std::count_if(series.begin(), series.end(), [k](const Series& s) { return s.panel == k; }));
}

}  // namespace triax::report
