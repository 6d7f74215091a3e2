// The figure module: figures as values, their gnuplot scripts, and the
// pictures gnuplot draws from them. The drawing tests run the real gnuplot
// (Debian: gnuplot-nox) and fail, saying so, when it is missing.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/figure.hpp"
#include "report/gnuplot.hpp"

namespace triax::report {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A fresh directory per test, and the environment restored after it.
class FigureTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / info->test_suite_name() / info->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    if (const char* old = std::getenv("TRIAX_GNUPLOT")) saved_ = old;
  }
  void TearDown() override {
    if (saved_)
      ::setenv("TRIAX_GNUPLOT", saved_->c_str(), 1);
    else
      ::unsetenv("TRIAX_GNUPLOT");
  }
  // The real gnuplot; the test fails (not skips) without it.
  std::string gnuplot() {
    try {
      return find_gnuplot();
    } catch (const std::runtime_error& error) {
      ADD_FAILURE() << "these tests need gnuplot: install gnuplot-nox (apt-get install gnuplot-nox): "
                    << error.what();
      return "";
    }
  }
  // An executable shell script standing in for gnuplot.
  std::string fake_gnuplot(const std::string& body) {
    const fs::path path = dir_ / "fake-gnuplot";
    std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
    fs::permissions(path, fs::perms::owner_all);
    return path.string();
  }
  fs::path dir_;
  std::optional<std::string> saved_;
};

Series line(const std::string& title, std::vector<double> x, std::vector<double> y, std::size_t panel = 0,
            Series::Style style = Series::Style::lines) {
  Series s;
  s.title = title;
  s.style = style;
  s.x = std::move(x);
  s.y = std::move(y);
  s.panel = panel;
  return s;
}

// Two panels like the study's Fig. 7 (stress ratio and volumetric strain
// against axial strain), three series above and two below.
Figure two_panel_figure() {
  Figure f;
  f.name = "fig07_shear";
  f.title = "Fig. 7: drained shear at 100 kPa";
  f.panels.resize(2);
  f.panels[0].x.label = "axial strain (%)";
  f.panels[0].y.label = "stress ratio q/p'";
  f.panels[1].x.label = "axial strain (%)";
  f.panels[1].y.label = "volumetric strain ε_v (%)";
  f.series.push_back(line("f_c = 0.00", {0, 1, 2, 3}, {0, 0.8, 1.1, 1.2}));
  f.series.push_back(line("f_c = 0.10", {0, 1, 2, kNaN}, {0, 0.7, kNaN, 1.0}));
  f.series.push_back(line("f_c = 0.20", {0, 1.5, 3}, {0, 0.6, 0.9}, 0, Series::Style::points));
  f.series.push_back(line("f_c = 0.10", {0, 1, 2, 3}, {0, -0.2, 0.1, 0.5}, 1, Series::Style::dashed));
  Series bars = line("peak ± 1 sd", {1, 2}, {0.3, 0.4}, 1, Series::Style::error_bars);
  bars.y_error = {0.05, 0.1};
  f.series.push_back(bars);
  return f;
}

Figure surface_figure() {
  Figure f;
  f.name = "fig12_surface";
  f.title = "Fig. 12: failure surface";
  f.three_d = true;
  f.panels.resize(1);
  f.panels[0].x.label = "fines content";
  f.panels[0].y.label = "confining pressure (kPa)";
  f.panels[0].y.log = true;
  f.panels[0].z.label = "peak stress ratio";
  Series surface;
  surface.title = "Eq. 10";
  surface.style = Series::Style::surface;
  surface.grid_rows = 3;
  for (double fc : {0.0, 0.1, 0.2})
    for (double p : {10.0, 100.0, 1000.0}) {
      surface.x.push_back(fc);
      surface.y.push_back(p);
      surface.z.push_back(1.2 - fc - 0.05 * std::log10(p));
    }
  surface.z[4] = kNaN;  // a hole in the grid
  f.series.push_back(surface);
  Series points = line("DEM peaks", {0.0, 0.1, 0.2}, {10, 100, 1000}, 0, Series::Style::points);
  points.z = {1.15, 1.0, 0.85};
  f.series.push_back(points);
  return f;
}

// The text between "$dN << EOD\n" and the next "EOD\n".
std::string block(const std::string& script, std::size_t n) {
  const std::string head = "$d" + std::to_string(n) + " << EOD\n";
  const std::size_t begin = script.find(head);
  if (begin == std::string::npos) return "(no block " + std::to_string(n) + ")";
  const std::size_t start = begin + head.size();
  return script.substr(start, script.find("EOD\n", start) - start);
}

std::size_t count_lines_starting(const std::string& script, const std::string& prefix) {
  std::size_t n = 0;
  std::size_t at = 0;
  while (at < script.size()) {
    if (script.compare(at, prefix.size(), prefix) == 0) ++n;
    const std::size_t end = script.find('\n', at);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  return n;
}

// The colour of each plot item of `script` whose title is `title`, in order.
std::vector<std::string> colours_of(const std::string& script, const std::string& title) {
  // A plain search, not std::regex: GCC 12 at -O1 with the sanitizers warns
  // (-Wmaybe-uninitialized) inside <regex>, which -Werror makes fatal.
  std::vector<std::string> found;
  const std::string item = "title \"" + title + "\" ";
  for (std::size_t at = script.find(item); at != std::string::npos; at = script.find(item, at + 1)) {
    const std::size_t end_of_line = script.find('\n', at);
    const std::size_t colour = script.find(" lc rgb '#", at);
    if (colour != std::string::npos && colour < end_of_line) found.push_back(script.substr(colour + 9, 7));
  }
  return found;
}

TEST(Figure, SeriesInPanelCountsTheSeriesOfEachPanel) {
  const Figure f = two_panel_figure();
  EXPECT_EQ(f.series_in_panel(0), 3u);
  EXPECT_EQ(f.series_in_panel(1), 2u);
  EXPECT_EQ(f.series_in_panel(2), 0u);
}

TEST(GnuplotScript, TwoPanelsGiveOnePlotPerPanelPerPicture) {
  Figure f = two_panel_figure();
  f.panels[0].y.log = true;
  const std::string script = gnuplot_script(f);
  EXPECT_EQ(count_lines_starting(script, "plot "), 4u);  // 2 panels x (svg, png)
  EXPECT_EQ(count_lines_starting(script, "splot "), 0u);
  EXPECT_EQ(count_lines_starting(script, "set multiplot layout 2,1"), 2u);
  EXPECT_EQ(count_lines_starting(script, "set terminal svg size 900,650 dynamic font \"Sans,12\""), 1u);
  EXPECT_EQ(count_lines_starting(script, "set terminal pngcairo size 1200,870 font \"Sans,12\""), 1u);
  EXPECT_NE(script.find("set output \"fig07_shear.svg\"\n"), std::string::npos);
  EXPECT_NE(script.find("set output \"fig07_shear.png\"\n"), std::string::npos);
  EXPECT_EQ(count_lines_starting(script, "set logscale y"), 2u);  // panel 1, once per picture
  EXPECT_EQ(count_lines_starting(script, "unset logscale x"), 4u);
  for (const char* title : {"f_c = 0.00", "f_c = 0.10", "f_c = 0.20", "peak ± 1 sd"})
    EXPECT_NE(script.find(std::string("title \"") + title + "\""), std::string::npos) << title;
  EXPECT_NE(script.find("set ylabel \"stress ratio q/p'\"\n"), std::string::npos);
  EXPECT_NE(script.find("set ylabel \"volumetric strain ε_v (%)\"\n"), std::string::npos);
  EXPECT_NE(script.find("with yerrorbars"), std::string::npos);
  EXPECT_NE(script.find("using 1:2:3 title \"peak ± 1 sd\""), std::string::npos);
  EXPECT_NE(script.find("dt 2"), std::string::npos);
  // The panels share the x range, widened to round numbers: data in [0, 3].
  EXPECT_EQ(count_lines_starting(script, "set xrange [0:3]"), 4u);
}

// Figs. 10 and 14: a shear's records end a hair past 20 % strain; the
// axis ends at 20 (gnuplot's autoscale said 25), one panel or several.
TEST(GnuplotScript, AStrainAxisEndsAtTheRoundNumberTheDataReach) {
  for (const std::size_t panels : {1u, 2u}) {
    Figure f;
    f.name = "fig14_strain";
    f.title = "strain";
    for (std::size_t k = 0; k < panels; ++k) {
      Panel panel;
      panel.x.label = "axial strain (%)";
      panel.y.label = "q/p";
      f.panels.push_back(panel);
    }
    Series s;
    s.title = "curve";
    s.x = {0, 5, 10, 20.00004};
    s.y = {0, 1, 1.2, 1.1};
    for (std::size_t k = 0; k < panels; ++k) {
      s.panel = k;
      f.series.push_back(s);
    }
    const std::string script = gnuplot_script(f);
    EXPECT_EQ(count_lines_starting(script, "set xrange [0:20]"), 2u * panels) << panels << " panel(s)\n" << script;
    f.series[0].x.back() = 20.1;  // 2 % of a step past: a real overshoot widens it
    EXPECT_EQ(count_lines_starting(gnuplot_script(f), "set xrange [0:25]"), 2u * panels);
  }
}

TEST(GnuplotScript, DatablocksHoldExactlyTheFinitePoints) {
  Figure f = two_panel_figure();
  f.series[0].y[1] = 0.1;  // prints as the shortest text that reads back the same
  f.series[0].x[3] = kInf;
  const std::string script = gnuplot_script(f);
  EXPECT_EQ(block(script, 0), "0 0\n1 0.1\n2 1.1\n");
  EXPECT_EQ(block(script, 1), "0 0\n1 0.7\n");  // (2, NaN) and (NaN, 1) left out
  EXPECT_EQ(block(script, 2), "0 0\n1.5 0.6\n3 0.9\n");
  EXPECT_EQ(block(script, 4), "1 0.3 0.05\n2 0.4 0.1\n");
  EXPECT_EQ(script.find("nan"), std::string::npos);
  EXPECT_EQ(script.find("inf"), std::string::npos);
  // Round trip at full precision.
  f.series[0].y[1] = 1.0 / 3.0;
  const std::string exact = block(gnuplot_script(f), 0);
  const std::size_t at = exact.find("\n1 ") + 3;
  EXPECT_EQ(std::stod(exact.substr(at, exact.find('\n', at) - at)), 1.0 / 3.0);
}

TEST(GnuplotScript, LogAxesLeaveOutWhatTheyCannotPlace) {
  Figure f;
  f.name = "log";
  f.panels.resize(1);
  f.panels[0].x.log = true;
  f.series.push_back(line("p", {-10, 0, 10, 100}, {1, 2, 3, 4}));
  const std::string script = gnuplot_script(f);
  EXPECT_EQ(count_lines_starting(script, "set logscale x"), 2u);
  EXPECT_EQ(block(script, 0), "10 3\n100 4\n");
}

TEST(GnuplotScript, TheSameFigureGivesTheSameBytes) {
  EXPECT_EQ(gnuplot_script(two_panel_figure()), gnuplot_script(two_panel_figure()));
  EXPECT_EQ(gnuplot_script(surface_figure()), gnuplot_script(surface_figure()));
  Figure other = two_panel_figure();
  other.series[0].y[1] = 0.81;
  EXPECT_NE(gnuplot_script(other), gnuplot_script(two_panel_figure()));
}

TEST(GnuplotScript, ATitleKeepsItsColourAcrossPanels) {
  const std::string script = gnuplot_script(two_panel_figure());
  const std::vector<std::string> shared = colours_of(script, "f_c = 0.10");
  ASSERT_EQ(shared.size(), 4u);  // two panels x two pictures
  for (const std::string& c : shared) EXPECT_EQ(c, shared[0]);
  std::set<std::string> panel0;
  for (const char* title : {"f_c = 0.00", "f_c = 0.10", "f_c = 0.20"}) {
    const std::vector<std::string> c = colours_of(script, title);
    ASSERT_FALSE(c.empty()) << title;
    panel0.insert(c[0]);
  }
  EXPECT_EQ(panel0.size(), 3u);  // distinct within the panel
  ASSERT_FALSE(colours_of(script, "peak ± 1 sd").empty());
  EXPECT_NE(colours_of(script, "peak ± 1 sd")[0], shared[0]);
  // A colour key ties a differently titled series to that colour.
  Figure keyed = two_panel_figure();
  for (Series& s : keyed.series)
    if (s.title == "peak ± 1 sd") s.colour_key = "f_c = 0.10";
  EXPECT_EQ(colours_of(gnuplot_script(keyed), "peak ± 1 sd")[0], shared[0]);
}

TEST(GnuplotScript, ASurfaceIsAGridOfRowsWithItsHolesKept) {
  const std::string script = gnuplot_script(surface_figure());
  EXPECT_EQ(count_lines_starting(script, "splot "), 2u);
  EXPECT_EQ(count_lines_starting(script, "plot "), 0u);
  EXPECT_EQ(count_lines_starting(script, "set logscale y"), 2u);
  const std::string grid = block(script, 0);
  EXPECT_EQ(std::count(grid.begin(), grid.end(), '\n'), 9 + 2);  // 9 points, a blank line between rows
  EXPECT_NE(grid.find("\n\n0.1 10 "), std::string::npos);
  EXPECT_NE(grid.find("0.1 100 NaN\n"), std::string::npos);
  EXPECT_EQ(block(script, 1), "0 10 1.15\n0.1 100 1\n0.2 1000 0.85\n");
  EXPECT_NE(script.find("title \"Eq. 10\" with lines"), std::string::npos);
}

TEST(GnuplotScript, InvalidFiguresAreRefusedWithTheSeriesNamed) {
  Figure f = two_panel_figure();
  f.series[2].y.pop_back();
  try {
    gnuplot_script(f);
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("series 2 ('f_c = 0.20')"), std::string::npos) << error.what();
  }
  f = two_panel_figure();
  f.name = "Fig 7";
  EXPECT_THROW(gnuplot_script(f), std::invalid_argument);
  f = two_panel_figure();
  f.series[4].panel = 2;
  EXPECT_THROW(gnuplot_script(f), std::invalid_argument);
  f = surface_figure();
  f.series[0].grid_rows = 2;  // 9 points are not 2 rows
  EXPECT_THROW(gnuplot_script(f), std::invalid_argument);
}

TEST(SvgSeriesCount, CountsThePlotGroups) {
  EXPECT_EQ(svg_series_count(""), 0u);
  EXPECT_EQ(svg_series_count("<g id=\"gnuplot_plot_1a\" ><title>a</title></g>\n"
                             "<g id=\"gnuplot_plot_2a\" ></g><g id=\"gnuplot_canvas\">"),
            2u);
}

TEST_F(FigureTest, DrawsTwoPanelsWithEverySeries) {
  const std::string program = gnuplot();
  ASSERT_FALSE(program.empty());
  const Figure f = two_panel_figure();
  draw(f, dir_, program);
  for (const char* ext : {".gp", ".svg", ".png"})
    EXPECT_GT(fs::file_size(dir_ / (f.name + ext)), 0u) << ext;
  EXPECT_EQ(text_of(dir_ / "fig07_shear.gp"), gnuplot_script(f));
  const std::string svg = text_of(dir_ / "fig07_shear.svg");
  EXPECT_EQ(svg_series_count(svg), 5u);
  // Printed as written: no enhanced-text subscript for f_c, UTF-8 kept.
  EXPECT_NE(svg.find("f_c = 0.10"), std::string::npos);
  EXPECT_NE(svg.find("ε_v"), std::string::npos);
  EXPECT_EQ(text_of(dir_ / "fig07_shear.png").substr(1, 3), "PNG");
}

TEST_F(FigureTest, DrawsASurfaceWithPoints) {
  const std::string program = gnuplot();
  ASSERT_FALSE(program.empty());
  const Figure f = surface_figure();
  draw(f, dir_, program);
  for (const char* ext : {".gp", ".svg", ".png"})
    EXPECT_GT(fs::file_size(dir_ / (f.name + ext)), 0u) << ext;
  EXPECT_EQ(svg_series_count(text_of(dir_ / "fig12_surface.svg")), 2u);
}

TEST_F(FigureTest, AFigureOfEmptySeriesStillDrawsEveryLegendEntry) {
  const std::string program = gnuplot();
  ASSERT_FALSE(program.empty());
  Figure f;
  f.name = "empty";
  f.title = "nothing yet";
  f.panels.resize(2);
  f.panels[0].x.log = true;
  f.series.push_back(line("no runs", {}, {}));
  f.series.push_back(line("all NaN", {kNaN, 1}, {1, kNaN}, 0, Series::Style::points));
  f.series.push_back(line("only x <= 0 on a log axis", {-1, 0}, {1, 2}, 0));
  f.series.push_back(line("no runs either", {}, {}, 1, Series::Style::linespoints));
  const std::string script = gnuplot_script(f);
  EXPECT_EQ(block(script, 0), "NaN NaN\n");  // one undefined point: gnuplot still lists the series
  EXPECT_EQ(block(script, 1), "NaN NaN\n");
  EXPECT_EQ(block(script, 2), "NaN NaN\n");
  EXPECT_EQ(count_lines_starting(script, "set yrange [0:1]"), 4u);  // autoscale would fail
  draw(f, dir_, program);
  EXPECT_EQ(svg_series_count(text_of(dir_ / "empty.svg")), 4u);
  EXPECT_GT(fs::file_size(dir_ / "empty.png"), 0u);

  Figure surface = surface_figure();
  surface.name = "empty_surface";
  for (double& z : surface.series[0].z) z = kNaN;
  surface.series[1].x.clear();
  surface.series[1].y.clear();
  surface.series[1].z.clear();
  draw(surface, dir_, program);
  EXPECT_EQ(svg_series_count(text_of(dir_ / "empty_surface.svg")), 2u);
}

TEST_F(FigureTest, QuotesAndMarkupInTitlesAreDrawnAsWritten) {
  const std::string program = gnuplot();
  ASSERT_FALSE(program.empty());
  Figure f;
  f.name = "quotes";
  f.title = "it's q/p' & <everything> {at} 100% ^2 \\";
  f.panels.resize(1);
  f.panels[0].x.label = "p' (kPa)";
  f.series.push_back(line("Rowe's line, f_c = 0.10\\", {1, 2}, {3, 4}));
  f.series.push_back(line("'", {1, 2}, {4, 3}, 0, Series::Style::linespoints));
  f.series.push_back(line("\"x\" \\' \\101 \\n @x $y", {1, 2}, {2, 2}, 0, Series::Style::dashed));
  const std::string script = gnuplot_script(f);
  EXPECT_NE(script.find("title \"'\" with"), std::string::npos);
  EXPECT_NE(script.find("title \"\\\"x\\\" \\\\' \\\\101 \\\\n @x $y\" with"), std::string::npos);
  draw(f, dir_, program);
  const std::string svg = text_of(dir_ / "quotes.svg");
  EXPECT_EQ(svg_series_count(svg), 3u);
  EXPECT_NE(svg.find("Rowe's line, f_c = 0.10\\<"), std::string::npos);
  EXPECT_NE(svg.find("<text>'</text>"), std::string::npos);
  EXPECT_NE(svg.find("\"x\" \\' \\101 \\n @x $y"), std::string::npos);
  EXPECT_NE(svg.find("it's q/p' &amp; &lt;everything> {at} 100% ^2 \\<"), std::string::npos);
}

TEST_F(FigureTest, AFailingGnuplotIsAnErrorWithItsMessages) {
  const Figure f = two_panel_figure();
  try {
    draw(f, dir_, fake_gnuplot("echo 'line 12: undefined variable: x' >&2; exit 3"));
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("fig07_shear.gp"), std::string::npos) << what;
    EXPECT_NE(what.find("exit 3"), std::string::npos) << what;
    EXPECT_NE(what.find("line 12: undefined variable: x"), std::string::npos) << what;
  }
  try {
    draw(f, dir_, "/bin/false");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("failed (exit 1)"), std::string::npos) << error.what();
  }
  // Exit 0 without pictures is a failure too; the old pictures do not count.
  std::ofstream(dir_ / "fig07_shear.svg") << "old";
  try {
    draw(f, dir_, fake_gnuplot("echo done; exit 0"));
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("fig07_shear.svg is missing"), std::string::npos) << error.what();
  }
  // The program runs in the figure's directory with the script as argument.
  draw(f, dir_, fake_gnuplot("test -f \"$2\" && echo svg > fig07_shear.svg && echo png > fig07_shear.png"));
  EXPECT_EQ(text_of(dir_ / "fig07_shear.png"), "png\n");
}

TEST_F(FigureTest, FindGnuplotHonoursTriaxGnuplot) {
  const std::string fake = fake_gnuplot("exit 0");
  ::setenv("TRIAX_GNUPLOT", fake.c_str(), 1);
  EXPECT_EQ(find_gnuplot(), fake);
  const std::string missing = (dir_ / "no-such-gnuplot").string();
  ::setenv("TRIAX_GNUPLOT", missing.c_str(), 1);
  try {
    find_gnuplot();
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find("TRIAX_GNUPLOT=" + missing), std::string::npos) << what;
    EXPECT_NE(what.find("apt-get install gnuplot-nox"), std::string::npos) << what;
  }
  fs::permissions(fake, fs::perms::owner_read | fs::perms::owner_write);  // not executable
  ::setenv("TRIAX_GNUPLOT", fake.c_str(), 1);
  EXPECT_THROW(find_gnuplot(), std::runtime_error);
  ::unsetenv("TRIAX_GNUPLOT");
  EXPECT_NO_THROW(find_gnuplot()) << "install gnuplot-nox (apt-get install gnuplot-nox)";
}

}  // namespace
}  // namespace triax::report
