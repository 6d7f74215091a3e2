#include "report/gnuplot.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include "core/process.hpp"
#include "io/text_file.hpp"

namespace triax::report {
namespace {

namespace fs = std::filesystem;

// Matplotlib's "tab10": ten colours told apart on screen and on paper,
// cycled when a figure has more legend titles than that.
constexpr std::array<const char*, 10> kColours = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                                  "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

// Most of gnuplot's output a failure message keeps (its last lines: gnuplot
// stops at the first error), and most of it read at all.
constexpr std::size_t kMessageTail = 4000;
constexpr std::size_t kOutputLimit = 1 << 20;

// The shortest text that reads back as the same double (std::to_chars):
// deterministic, and exact.
std::string number(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// A gnuplot double-quoted string holding `text` as written: \\ and \"
// escaped (the only escapes then left are those), control characters (a
// newline would end the command) as spaces. Not single quotes: gnuplot's
// scanner takes \' as an escaped quote even there, so a title ending in a
// backslash would swallow the rest of the line.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '\\' || c == '"') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Characters on screen of a UTF-8 string (bytes that do not continue one).
std::size_t utf8_length(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

std::string series_name(const Figure& figure, std::size_t s) {
  return "series " + std::to_string(s) + " ('" + figure.series[s].title + "')";
}

[[noreturn]] void invalid(const Figure& figure, const std::string& what) {
  throw std::invalid_argument("figure " + (figure.name.empty() ? std::string("(unnamed)") : figure.name) + ": " +
                              what);
}

void check_axis(const Figure& figure, const Axis& axis, const std::string& where) {
  for (const auto& bound : {axis.min, axis.max}) {
    if (!bound) continue;
    if (!std::isfinite(*bound)) invalid(figure, where + ": a range bound is not finite");
    if (axis.log && *bound <= 0) invalid(figure, where + ": log axis with a bound <= 0 (" + number(*bound) + ")");
  }
  if (axis.min && axis.max && !(*axis.min < *axis.max))
    invalid(figure, where + ": min " + number(*axis.min) + " is not below max " + number(*axis.max));
}

void check(const Figure& figure) {
  if (figure.name.empty() || !std::all_of(figure.name.begin(), figure.name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
      }))
    invalid(figure, "the name must be [a-z0-9_]+ (it is a file stem)");
  if (figure.panels.empty()) invalid(figure, "no panel");
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    const std::string where = "panel " + std::to_string(k);
    check_axis(figure, figure.panels[k].x, where + " x axis");
    check_axis(figure, figure.panels[k].y, where + " y axis");
    if (figure.three_d) check_axis(figure, figure.panels[k].z, where + " z axis");
    if (figure.series_in_panel(k) == 0) invalid(figure, where + " has no series (gnuplot cannot draw an empty plot)");
  }
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const Series& series = figure.series[s];
    const std::string where = series_name(figure, s);
    if (series.panel >= figure.panels.size())
      invalid(figure, where + ": panel " + std::to_string(series.panel) + " of " +
                          std::to_string(figure.panels.size()));
    if (series.y.size() != series.x.size())
      invalid(figure, where + ": " + std::to_string(series.x.size()) + " x values but " +
                          std::to_string(series.y.size()) + " y values");
    if (figure.three_d && series.z.size() != series.x.size())
      invalid(figure, where + ": " + std::to_string(series.x.size()) + " x values but " +
                          std::to_string(series.z.size()) + " z values");
    if (!figure.three_d && !series.z.empty()) invalid(figure, where + ": z values in a 2D figure");
    if (series.style == Series::Style::error_bars) {
      if (figure.three_d) invalid(figure, where + ": error bars in a 3D figure");
      if (series.y_error.size() != series.y.size())
        invalid(figure, where + ": " + std::to_string(series.y.size()) + " y values but " +
                            std::to_string(series.y_error.size()) + " errors");
    }
    if (series.style == Series::Style::surface) {
      if (!figure.three_d) invalid(figure, where + ": a surface in a 2D figure");
      if (!series.x.empty() && (series.grid_rows == 0 || series.x.size() % series.grid_rows != 0))
        invalid(figure, where + ": " + std::to_string(series.x.size()) + " points are not a grid of " +
                            std::to_string(series.grid_rows) + " rows");
    }
  }
}

// A value gnuplot can place on the axis: finite, and positive on a log axis
// (gnuplot cannot, and stops at a plot whose points all fail this).
bool placeable(double value, const Axis& axis) { return std::isfinite(value) && (!axis.log || value > 0); }

bool placeable_point(const Figure& figure, const Series& series, std::size_t i) {
  const Panel& panel = figure.panels[series.panel];
  if (!placeable(series.x[i], panel.x) || !placeable(series.y[i], panel.y)) return false;
  if (figure.three_d && !placeable(series.z[i], panel.z)) return false;
  if (series.style == Series::Style::error_bars && !std::isfinite(series.y_error[i])) return false;
  return true;
}

// The datablock's lines: "x y", "x y z" or "x y dy". A point with a value
// that cannot be placed is left out, except in a surface, where it is
// written as NaN so that the grid keeps its shape (gnuplot leaves out the
// mesh lines through it). A series with no point to place gets one line
// of NaN: gnuplot then still lists it (an empty block is left out of an
// splot altogether, legend entry and all).
std::string datablock(const Figure& figure, std::size_t s) {
  const Series& series = figure.series[s];
  const Panel& panel = figure.panels[series.panel];
  const std::string head = "$d" + std::to_string(s) + " << EOD\n";
  std::string text = head;
  if (series.style == Series::Style::surface) {
    const std::size_t columns = series.x.empty() ? 0 : series.x.size() / series.grid_rows;
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (i > 0 && i % columns == 0) text += "\n";
      const auto add = [&text](double v, const Axis& axis, char end) {
        text += placeable(v, axis) ? number(v) : std::string("NaN");
        text += end;
      };
      add(series.x[i], panel.x, ' ');
      add(series.y[i], panel.y, ' ');
      add(series.z[i], panel.z, '\n');
    }
  } else {
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      if (!placeable_point(figure, series, i)) continue;
      text += number(series.x[i]);
      text += ' ';
      text += number(series.y[i]);
      if (figure.three_d) {
        text += ' ';
        text += number(series.z[i]);
      }
      if (series.style == Series::Style::error_bars) {
        text += ' ';
        text += number(series.y_error[i]);
      }
      text += '\n';
    }
  }
  if (text == head) {
    const bool three = figure.three_d || series.style == Series::Style::error_bars;
    text += three ? "NaN NaN NaN\n" : "NaN NaN\n";
  }
  return text + "EOD\n";
}

// The smallest and largest x of the figure's placeable points that `axis`
// can place too: the x range the panels share.
struct Extent {
  std::optional<double> lo, hi;
};

Extent shared_x(const Figure& figure, const Axis& axis) {
  Extent e;
  for (const Series& series : figure.series)
    for (std::size_t i = 0; i < series.x.size(); ++i) {
      const double x = series.x[i];
      if (!placeable_point(figure, series, i) || !placeable(x, axis)) continue;
      e.lo = e.lo ? std::min(*e.lo, x) : x;
      e.hi = e.hi ? std::max(*e.hi, x) : x;
    }
  return e;
}

// m 10^q as the double nearest to that decimal (so it prints as written).
double decimal(long long m, int q) {
  double p = 1;
  for (int i = 0; i < std::abs(q); ++i) p *= 10;  // exact up to 1e22
  return q < 0 ? static_cast<double>(m) / p : static_cast<double>(m) * p;
}

// [lo, hi] widened to round numbers, as gnuplot's autoscale widens to
// tics: decades on a log axis, else multiples of a 1, 2 or 5 step giving
// 4 to 10 intervals.
std::pair<double, double> rounded(double lo, double hi, bool log) {
  if (log) {
    const int a = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int b = std::max(a + 1, static_cast<int>(std::ceil(std::log10(hi) - 1e-9)));
    if (std::abs(a) > 22 || std::abs(b) > 22) return {lo, hi};
    return {decimal(1, a), decimal(1, b)};
  }
  if (!(hi > lo)) {
    const double pad = lo == 0 ? 1 : 0.01 * std::abs(lo);
    return {lo - pad, hi + pad};
  }
  int q = static_cast<int>(std::floor(std::log10(hi - lo)));
  const double relative = (hi - lo) / std::pow(10.0, q);  // in [1, 10)
  long long m = 1;
  if (relative < 2) {
    m = 2;
    --q;
  } else if (relative < 4) {
    m = 5;
    --q;
  }
  if (std::abs(q) > 22) return {lo, hi};
  const double step = decimal(m, q);
  // A value past a round number by less than 0.1 % of a step (a shear's
  // last record a hair beyond 20 % strain) does not widen the range by a
  // whole step: the axis ends at 20, not 25.
  const double a = std::floor(lo / step + 1e-3), b = std::ceil(hi / step - 1e-3);
  if (std::abs(a) > 1e15 || std::abs(b) > 1e15) return {lo, hi};
  return {decimal(static_cast<long long>(a) * m, q), decimal(static_cast<long long>(b) * m, q)};
}

// The range command of one axis: its own bounds; else, for the x axis of a
// 2D figure, the round range of every panel's x values (the panels share
// it; gnuplot's autoscale would widen 20.001 to 25); else gnuplot's
// autoscale, unless the panel has nothing to place, where autoscale would
// fail: then a stand-in range.
std::string range(const std::string& which, const Axis& axis, const std::optional<Extent>& shared, bool empty) {
  std::optional<double> lo = axis.min, hi = axis.max;
  if (shared && shared->lo && (!lo || !hi)) {
    const auto [a, b] = rounded(*shared->lo, *shared->hi, axis.log);
    if (!lo && (!hi || a < *hi)) lo = a;
    if (!hi && b > *lo) hi = b;
  }
  if (empty && (!lo || !hi)) {
    if (!lo && !hi) {
      lo = axis.log ? 1 : 0;
      hi = axis.log ? 10 : 1;
    } else if (!lo) {
      lo = axis.log ? *hi / 10 : *hi - 1;
    } else {
      hi = axis.log ? *lo * 10 : *lo + 1;
    }
  }
  return "set " + which + "range [" + (lo ? number(*lo) : "*") + ":" + (hi ? number(*hi) : "*") + "]\n";
}

std::string axis_commands(const std::string& which, const Axis& axis, const std::optional<Extent>& shared,
                          bool empty) {
  std::string text = "set " + which + "label " + quoted(axis.label);
  text += which == "z" ? " rotate parallel\n" : "\n";  // beside the z axis, clear of its tics
  text += (axis.log ? "set logscale " : "unset logscale ") + which + "\n";
  return text + range(which, axis, shared, empty);
}

std::string style(Series::Style style) {
  switch (style) {
    case Series::Style::lines:
      return "with lines lw 1.5";
    case Series::Style::points:
      return "with points pt 7 ps 0.8";
    case Series::Style::linespoints:
      return "with linespoints lw 1.5 pt 7 ps 0.8";
    case Series::Style::dashed:
      return "with lines lw 1.5 dt 2";
    case Series::Style::error_bars:
      return "with yerrorbars pt 7 ps 0.8";
    case Series::Style::surface:
      return "with lines lw 1";
  }
  return "with lines";
}

// Colour by colour key (else legend title) across the figure, in order of
// first appearance, so that a title in two panels, or a fit and its points,
// have one colour; a series with neither has its own.
std::vector<std::size_t> colours(const Figure& figure) {
  std::map<std::string, std::size_t> by_key;
  std::vector<std::size_t> colour;
  std::size_t next = 0;
  for (const Series& series : figure.series) {
    const std::string& key = series.colour_key.empty() ? series.title : series.colour_key;
    if (key.empty()) {
      colour.push_back(next++);
      continue;
    }
    const auto [it, added] = by_key.emplace(key, next);
    if (added) ++next;
    colour.push_back(it->second);
  }
  return colour;
}

std::string panel_commands(const Figure& figure, std::size_t k, const std::vector<std::size_t>& colour) {
  const Panel& panel = figure.panels[k];
  const bool several = figure.panels.size() > 1;
  bool empty = true;
  for (const Series& series : figure.series)
    for (std::size_t i = 0; i < series.x.size() && empty; ++i)
      if (series.panel == k && placeable_point(figure, series, i)) empty = false;
  std::optional<Extent> shared;
  if (!figure.three_d) shared = shared_x(figure, panel.x);

  std::string text = "# Panel " + std::to_string(k + 1) + " of " + std::to_string(figure.panels.size()) + "\n";
  if (several || figure.title.empty())
    text += "unset title\n";
  else
    text += "set title " + quoted(figure.title) + "\n";
  text += axis_commands("x", panel.x, shared, empty);
  text += axis_commands("y", panel.y, std::nullopt, empty);
  if (figure.three_d) text += axis_commands("z", panel.z, std::nullopt, empty) + "set xyplane relative 0\n";
  text += figure.three_d ? "splot" : "plot";
  const char* separator = " ";
  for (std::size_t s = 0; s < figure.series.size(); ++s) {
    const Series& series = figure.series[s];
    if (series.panel != k) continue;
    const std::string columns = figure.three_d || series.style == Series::Style::error_bars ? "1:2:3" : "1:2";
    text += separator;
    text += "$d" + std::to_string(s) + " using " + columns + " title " + quoted(series.title) + " " +
            style(series.style) + " lc rgb '" + kColours[colour[s] % kColours.size()] + "'";
    separator = ", \\\n  ";
  }
  return text + "\n";
}

// The right margin (characters) that holds the legend beside the plot, the
// same in every panel so that their x axes line up.
std::size_t legend_margin(const Figure& figure) {
  std::size_t longest = 0;
  for (const Series& series : figure.series) longest = std::max(longest, utf8_length(series.title));
  return longest == 0 ? 4 : std::clamp<std::size_t>(longest + 10, 14, 50);
}

struct ProgramExit {
  bool success = false;
  std::string how;     // "exit 1", "killed by signal 9"
  std::string output;  // stdout and stderr, interleaved as written
};

// Runs program with `arguments` in `dir` (stdin empty, stdout and stderr
// into one pipe) and waits for it.
ProgramExit run_program(const std::string& program, const std::vector<std::string>& arguments, const fs::path& dir) {
  core::ChildSetup setup;
  setup.program = program;
  setup.arguments = arguments;
  setup.working_directory = dir.string();
  setup.directory_role = "the figure directory";
  const core::CapturedRun run = core::run_captured(setup, "", true, kOutputLimit);
  return ProgramExit{run.exit.exit_code == 0, run.exit.how, run.out};
}

std::string output_tail(const std::string& output) {
  if (output.empty()) return "(no output)";
  if (output.size() <= kMessageTail) return output;
  return "...\n" + output.substr(output.size() - kMessageTail);
}

}  // namespace

std::string gnuplot_script(const Figure& figure) {
  check(figure);
  const std::vector<std::size_t> colour = colours(figure);
  std::string script = "# " + figure.name + ".gp, written by triax-report: gnuplot " + figure.name +
                       ".gp writes " + figure.name + ".svg and " + figure.name + ".png here.\n";
  script += "set encoding utf8\n\n# The data, one block per series (values gnuplot cannot place left out).\n";
  for (std::size_t s = 0; s < figure.series.size(); ++s) script += datablock(figure, s);

  script += "\n# Every text is printed as written (noenhanced terminals: f_c is not a subscript).\n";
  script += "set key outside right top vertical\n";
  script += "set grid back lt 1 lc rgb '#d9d9d9'\n";
  if (!figure.three_d)  // fixed margins: the panels' axes line up
    script += "set lmargin 12\nset rmargin " + std::to_string(legend_margin(figure)) + "\n";

  std::string body;
  if (figure.panels.size() > 1) {
    body += "set multiplot layout " + std::to_string(figure.panels.size()) + ",1";
    if (!figure.title.empty()) body += " title " + quoted(figure.title);
    body += "\n";
  }
  for (std::size_t k = 0; k < figure.panels.size(); ++k) body += panel_commands(figure, k, colour);
  if (figure.panels.size() > 1) body += "unset multiplot\n";

  // Twice, once per picture: replot cannot repeat a multiplot.
  script += "\nset terminal svg size 900,650 dynamic font \"Sans,12\" noenhanced\n";
  script += "set output " + quoted(figure.name + ".svg") + "\n" + body + "unset output\n";
  script += "\nset terminal pngcairo size 1200,870 font \"Sans,12\" noenhanced\n";
  script += "set output " + quoted(figure.name + ".png") + "\n" + body + "unset output\n";
  return script;
}

std::string find_gnuplot() {
  const char* variable = std::getenv("TRIAX_GNUPLOT");
  if (variable != nullptr && *variable != '\0') {
    const std::string given = variable;
    const std::optional<std::string> found =
        given.find('/') == std::string::npos ? core::find_on_path(given)
                                             : (core::is_executable(given) ? std::optional<std::string>(given) : std::nullopt);
    if (!found)
      throw std::runtime_error("TRIAX_GNUPLOT=" + given +
                               " is not an executable file: point it at gnuplot, or unset it to use gnuplot from "
                               "PATH (Debian: apt-get install gnuplot-nox)");
    return *found;
  }
  if (const std::optional<std::string> found = core::find_on_path("gnuplot")) return *found;
  throw std::runtime_error(
      "gnuplot is not on PATH; the report's figures need it: apt-get install gnuplot-nox (or set TRIAX_GNUPLOT to "
      "its path)");
}

void draw(const Figure& figure, const fs::path& dir, const std::string& gnuplot) {
  const std::string script = gnuplot_script(figure);
  const fs::path gp = dir / (figure.name + ".gp");
  const std::vector<fs::path> pictures = {dir / (figure.name + ".svg"), dir / (figure.name + ".png")};
  // Old pictures out of the way first, so that only this run's can pass the check.
  for (const fs::path& picture : pictures) {
    std::error_code error;
    fs::remove(picture, error);
    if (error) throw std::runtime_error(picture.string() + ": cannot remove the old picture: " + error.message());
  }
  io::write_text_atomically(gp.string(), script);

  // The child enters dir before exec: a relative program path would then
  // name another file.
  std::string program = gnuplot;
  if (program.find('/') == std::string::npos) {
    const std::optional<std::string> found = core::find_on_path(program);
    if (!found) throw std::runtime_error(gnuplot + " is not on PATH: apt-get install gnuplot-nox");
    program = *found;
  }
  program = fs::absolute(program).string();

  // -d: no startup file (~/.gnuplot), so the pictures do not depend on the user.
  const ProgramExit run = run_program(program, {"-d", figure.name + ".gp"}, dir);
  const std::string what = gp.string() + ": gnuplot (" + program + ") ";
  if (!run.success) throw std::runtime_error(what + "failed (" + run.how + "):\n" + output_tail(run.output));
  for (const fs::path& picture : pictures) {
    std::error_code error;
    const auto size = fs::file_size(picture, error);
    if (error || size == 0)
      throw std::runtime_error(what + "exited 0 but " + picture.filename().string() +
                               (error ? " is missing" : " is empty") + "; its output:\n" + output_tail(run.output));
  }
}

std::size_t svg_series_count(const std::string& svg_text) {
  static const std::string kGroup = "<g id=\"gnuplot_plot_";
  std::size_t count = 0;
  for (std::size_t at = svg_text.find(kGroup); at != std::string::npos; at = svg_text.find(kGroup, at + kGroup.size()))
    ++count;
  return count;
}

}  // namespace triax::report
