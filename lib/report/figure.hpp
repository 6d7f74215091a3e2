#pragma once
// A figure as data: panels of axes and the series drawn in them, with no
// knowledge of the study. study_figures.cpp builds them from artifacts;
// gnuplot.hpp turns them into a gnuplot script and runs it. Keeping the
// figure a plain value lets tests check what is drawn (series, points)
// without a plotting program, and lets users rerun the script by hand.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace triax::report {

struct Axis {
  std::string label;  // with its unit: "confining pressure (kPa)"
  bool log = false;   // logarithmic scale (the study's pressure axes)
  std::optional<double> min, max;
};

// One legend entry: a curve, a set of points, or (3D figures) a surface.
struct Series {
  enum class Style { lines, points, linespoints, dashed, error_bars, surface };
  std::string title;  // legend text, plain (no gnuplot markup)
  Style style = Style::lines;
  std::vector<double> x, y;
  std::vector<double> z;        // 3D figures only: same size as x
  std::vector<double> y_error;  // Style::error_bars: same size as y
  // Style::surface: the points are a grid of grid_rows rows of
  // x.size() / grid_rows points each (row-major), drawn as a mesh.
  std::size_t grid_rows = 0;
  std::size_t panel = 0;  // index into Figure::panels
  // Series with the same key share a colour (a fit and the points it fits);
  // empty: the title is the key, so a title keeps its colour across panels.
  std::string colour_key;
};

// A Series in one call: the figure builders' shorthand.
Series make_series(std::string title, Series::Style style, std::vector<double> x, std::vector<double> y,
                   std::size_t panel = 0, std::string colour_key = "");

struct Panel {
  Axis x, y;
  Axis z;  // 3D figures only
};

struct Figure {
  std::string name;     // file stem, e.g. "fig05_void_ratio": [a-z0-9_] only
  std::string title;    // "Fig. 5: void ratio during isotropic consolidation"
  std::string caption;  // one or two sentences for the report page
  bool three_d = false;
  std::vector<Panel> panels;  // stacked top to bottom, one or more
  std::vector<Series> series;

  // Series drawn in panel k (each is one legend entry).
  std::size_t series_in_panel(std::size_t k) const;
};

}  // namespace triax::report
