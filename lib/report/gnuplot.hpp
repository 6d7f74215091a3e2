#pragma once
// Figures drawn by gnuplot (Debian's gnuplot-nox: svg and pngcairo
// terminals), a well-kept plotting program, rather than a rasteriser of
// our own. Each figure becomes one self-contained script (its data inline
// as datablocks), kept beside the pictures so that a user can restyle and
// rerun it: `gnuplot fig05_void_ratio.gp`.
#include <filesystem>
#include <string>
#include <vector>

#include "report/figure.hpp"

namespace triax::report {

// The gnuplot script that writes <name>.svg and <name>.png into the
// current directory (paths in the script are bare file names). Pure: the
// same figure gives the same text. Values gnuplot cannot place (not
// finite, or <= 0 on a log axis) are left out of the data, except in a
// surface, whose grid keeps its shape with NaN there (no mesh line through
// it); a series with no point left is still listed (its data one NaN
// line), so that its legend entry tells the reader it is empty. Titles and
// labels are printed as written (UTF-8 kept, no enhanced-text markup).
// Throws std::invalid_argument naming the figure and series when the
// figure is malformed (name not [a-z0-9_]+, sizes that disagree, a panel
// with no series, a series in no panel, a bad range or grid).
std::string gnuplot_script(const Figure& figure);

// The gnuplot executable: $TRIAX_GNUPLOT if set and not empty (a path, or
// a bare name looked up on PATH), else `gnuplot` found on PATH. Throws
// std::runtime_error saying how to install it (apt-get install
// gnuplot-nox) when there is none, naming TRIAX_GNUPLOT when that is set
// but not an executable file.
std::string find_gnuplot();

// Writes <dir>/<name>.gp (atomically) and runs `gnuplot -d <name>.gp` in
// dir (-d: no ~/.gnuplot), producing <name>.svg and <name>.png; older
// pictures of that name are removed first. Throws std::runtime_error with
// gnuplot's own messages (its stdout and stderr) when it exits non-zero or
// a picture is missing or empty.
void draw(const Figure& figure, const std::filesystem::path& dir, const std::string& gnuplot);

// The legend entries (plotted series) in an SVG that gnuplot wrote: its
// <g id="gnuplot_plot_..."> groups. For tests and for the report's own
// check that every series was drawn.
std::size_t svg_series_count(const std::string& svg_text);

}  // namespace triax::report
