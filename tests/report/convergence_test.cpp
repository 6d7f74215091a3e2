// The convergence report's grouping and figures, on runs in memory: seeds
// are pooled, rates and cells are kept apart, and the differences from the
// slowest rate and the largest cell are what a brute-force sum gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "report/convergence.hpp"

namespace triax::report {
namespace {

ConvergenceRun run(std::size_t input, double fines, double kpa, double inertial, double cell, double peak) {
  ConvergenceRun r;
  r.input = input;
  r.fines_content = fines;
  r.confining_pressure = kpa * 1e3;
  r.inertial_number = inertial;
  r.cell_over_d_max = cell;
  r.peak_stress_ratio = peak;
  r.particles = static_cast<long>(100 * cell * cell * cell);
  r.final_volumetric_strain = -0.01 * peak;
  return r;
}

const ConvergenceGroup& find(const std::vector<ConvergenceGroup>& groups, double inertial, double cell) {
  for (const ConvergenceGroup& g : groups)
    if (g.inertial_number == inertial && std::abs(g.cell_over_d_max - cell) < 0.5) return g;
  throw std::runtime_error("no group");
}

const Figure* figure(const ConvergencePlan& plan, const std::string& name) {
  for (const Figure& f : plan.figures)
    if (f.name == name) return &f;
  return nullptr;
}

// Three seeds on 8 d_max cells at two rates, and one seed at 4 d_max.
std::vector<ConvergenceRun> study() {
  return {run(0, 0.20, 100, 1e-3, 7.9, 0.80), run(1, 0.201, 100, 1e-3, 8.0, 0.84), run(2, 0.199, 100, 1e-3, 8.1, 0.88),
          run(3, 0.20, 100, 1e-4, 7.9, 0.78), run(4, 0.20, 100, 1e-4, 8.0, 0.80), run(5, 0.20, 100, 1e-4, 8.1, 0.82),
          run(6, 0.20, 100, 1e-3, 4.0, 0.95)};
}

TEST(ConvergenceGroups, SeedsPoolAndRatesAndCellsStayApart) {
  const std::vector<ConvergenceGroup> groups = group_convergence_runs(study(), 0.01);
  ASSERT_EQ(groups.size(), 3u);
  const ConvergenceGroup& fast = find(groups, 1e-3, 8.0);
  ASSERT_EQ(fast.runs.size(), 3u);
  EXPECT_NEAR(fast.peak_mean, 0.84, 1e-12);
  // Sample standard deviation of 0.80, 0.84, 0.88: sqrt((0.04^2 * 2) / 2).
  EXPECT_NEAR(fast.peak_sd, 0.04, 1e-12);
  EXPECT_NEAR(fast.cell_over_d_max, 8.0, 1e-12);
  EXPECT_NEAR(fast.final_volumetric_strain_mean, -0.0084, 1e-12);
  const ConvergenceGroup& slow = find(groups, 1e-4, 8.0);
  EXPECT_NEAR(slow.peak_mean, 0.80, 1e-12);
  EXPECT_NEAR(fast.peak_minus_slowest, 0.04, 1e-12);
  EXPECT_EQ(slow.peak_minus_slowest, 0.0);
  const ConvergenceGroup& small = find(groups, 1e-3, 4.0);
  EXPECT_EQ(small.runs.size(), 1u);
  EXPECT_EQ(small.peak_sd, 0.0);
  EXPECT_NEAR(small.peak_minus_largest, 0.95 - 0.84, 1e-12);
  EXPECT_EQ(fast.peak_minus_largest, 0.0);
  EXPECT_EQ(small.peak_minus_slowest, 0.0);  // no slower test on its cell
}

TEST(ConvergenceGroups, OtherFinesOrPressureIsAnotherTest) {
  std::vector<ConvergenceRun> runs = {run(0, 0.0, 100, 1e-3, 8, 1.0), run(1, 0.2, 100, 1e-3, 8, 0.8),
                                      run(2, 0.0, 10, 1e-3, 8, 1.2), run(3, 0.0, 100, 1e-4, 8, 0.9)};
  const std::vector<ConvergenceGroup> groups = group_convergence_runs(runs, 0.01);
  ASSERT_EQ(groups.size(), 4u);
  // Sorted by fines content, pressure, cell, then I decreasing.
  EXPECT_EQ(groups[0].pressure_kpa, 10);
  EXPECT_EQ(groups[1].inertial_number, 1e-3);
  EXPECT_EQ(groups[2].inertial_number, 1e-4);
  EXPECT_NEAR(groups[1].peak_minus_slowest, 0.1, 1e-12);
  EXPECT_EQ(groups[3].fines_content, 0.2);
  EXPECT_EQ(groups[3].peak_minus_slowest, 0.0);
}

TEST(ConvergenceGroups, AnotherStiffnessReadingIsAnotherTestWithItsOwnLinesAndCurves) {
  std::vector<ConvergenceRun> runs = study();
  for (ConvergenceRun r : study()) {  // the same tests under the contact reading, 0.1 lower
    r.input += 10;
    r.stiffness = "contact_property";
    r.peak_stress_ratio -= 0.1;
    runs.push_back(r);
  }
  const std::vector<ConvergenceGroup> groups = group_convergence_runs(runs, 0.01);
  ASSERT_EQ(groups.size(), 6u);
  for (const ConvergenceGroup& g : groups) {
    EXPECT_EQ(g.test, g.stiffness == "ball_property" ? groups.front().test : groups.back().test);
    for (std::size_t k : g.runs) EXPECT_EQ(runs[k].stiffness, g.stiffness);
  }
  EXPECT_NE(groups.front().test, groups.back().test);
  // Differences stay within a reading: the contact runs' 8 d_max fast group
  // is 0.04 over its own slow one, as the ball runs' is.
  for (const ConvergenceGroup& g : groups)
    if (g.inertial_number == 1e-3 && std::abs(g.cell_over_d_max - 8) < 0.5) {
      EXPECT_NEAR(g.peak_minus_slowest, 0.04, 1e-12);
    }

  const ConvergencePlan plan = convergence_plan(runs, groups, {});
  EXPECT_EQ(figure(plan, "convergence_rate")->series.size(), 4u);  // a specimen and its dilation, per reading
  EXPECT_EQ(figure(plan, "convergence_size")->series.size(), 2u);
  EXPECT_NE(figure(plan, "curves_fc20_100kpa"), nullptr);
  const Figure* contact = figure(plan, "curves_fc20_100kpa_contact_property");
  ASSERT_NE(contact, nullptr);
  EXPECT_NE(contact->title.find("stiffness contact_property"), std::string::npos) << contact->title;
  EXPECT_EQ(plan.tables[0].columns[2], "stiffness");
  EXPECT_EQ(plan.tables[0].rows.back()[2], "contact_property");
  EXPECT_EQ(plan.tables[1].columns[3], "stiffness");
  // k0 joins the label when it is not the study's; figure names keep to [a-z0-9_].
  for (ConvergenceRun& r : runs)
    if (r.stiffness == "contact_property") r.stiffness = "ball_property, k0 800 MPa";
  const ConvergencePlan stiffer = convergence_plan(runs, group_convergence_runs(runs, 0.01), {});
  EXPECT_NE(figure(stiffer, "curves_fc20_100kpa_ball_property_k0_800_mpa"), nullptr);
  // Default runs alone: no such column.
  const std::vector<ConvergenceRun> ball = study();
  EXPECT_EQ(convergence_plan(ball, group_convergence_runs(ball, 0.01), {}).tables[0].columns[2], "cell / d_max");
}

TEST(ConvergencePlan, DrawsRateAndSizeFiguresFromTheGroups) {
  const std::vector<ConvergenceRun> runs = study();
  const std::vector<ConvergenceGroup> groups = group_convergence_runs(runs, 0.01);
  const ConvergencePlan plan = convergence_plan(runs, groups, {});
  const Figure* rate = figure(plan, "convergence_rate");
  ASSERT_NE(rate, nullptr);
  // One specimen (8 d_max) at two rates: its peak and its dilation panel.
  ASSERT_EQ(rate->series.size(), 2u);
  EXPECT_EQ(rate->series[0].x, (std::vector<double>{1e-4, 1e-3}));
  EXPECT_NEAR(rate->series[0].y[0], 0.80, 1e-12);
  EXPECT_NEAR(rate->series[0].y[1], 0.84, 1e-12);
  EXPECT_EQ(rate->series[1].panel, 1u);
  EXPECT_TRUE(rate->panels[0].x.log);
  const Figure* size = figure(plan, "convergence_size");
  ASSERT_NE(size, nullptr);
  // I = 1e-3 has two cells; I = 1e-4 only one, so no line.
  ASSERT_EQ(size->series.size(), 1u);
  EXPECT_EQ(size->series[0].style, Series::Style::error_bars);
  EXPECT_NEAR(size->series[0].x[0], 4.0, 1e-12);
  EXPECT_NEAR(size->series[0].y_error[1], 0.04, 1e-12);
  EXPECT_TRUE(plan.not_drawn.empty());
  // A table row per group and per test.
  EXPECT_EQ(plan.tables[0].rows.size(), groups.size());
  EXPECT_EQ(plan.tables[1].rows.size(), runs.size());
}

// A run with curves: the walls' stress ratio 1 + strain, and networks whose
// C-C part peaks where the walls' does; `fines` 0 leaves the networks out.
ConvergenceRun with_curves(std::size_t input, double kpa, double cell, long fines) {
  ConvergenceRun r = run(input, fines ? 0.20 : 0.0, kpa, 1e-4, cell, 0);
  r.fine_particles = fines;
  for (int i = 0; i <= 200; ++i) {
    const double strain = 0.001 * i;  // to 20 %
    const double bump = std::exp(-std::pow((strain - 0.04) / 0.02, 2));
    r.axial_strain.push_back(strain);
    r.stress_ratio.push_back(0.8 + 0.5 * bump);
    r.stress_ratio_cc.push_back(0.6 + 0.4 * bump);
    r.stress_ratio_cf.push_back(0.15 + 0.1 * bump);
    r.stress_ratio_ff.push_back(0.01 + 0.002 * i);
  }
  r.peak_stress_ratio = 1.3;
  r.peak_axial_strain = 0.0401;  // between rows 40 and 41: row 40 is nearer
  return r;
}

TEST(ConvergencePlan, DrawsEachRepeatedTestsCurvesAndTheNetworksAtThePeak) {
  // f_c = 20 % at 200 kPa on two cells (Fig. 11's check), f_c = 0 once.
  const std::vector<ConvergenceRun> runs = {with_curves(0, 200, 6, 3000), with_curves(1, 200, 15, 47000),
                                            with_curves(2, 200, 15, 0)};
  const NetworksAtPeak at = networks_at_peak(runs[0]);
  EXPECT_DOUBLE_EQ(at.cc, runs[0].stress_ratio_cc[40]);
  EXPECT_DOUBLE_EQ(at.ff, 0.01 + 0.002 * 40);
  ConvergenceRun bare = runs[0];
  bare.stress_ratio_cc.clear();
  EXPECT_TRUE(std::isnan(networks_at_peak(bare).cf));

  const ConvergencePlan plan = convergence_plan(runs, group_convergence_runs(runs, 0.01), {});
  EXPECT_EQ(figure(plan, "curves_fc0_200kpa"), nullptr);  // run once
  const Figure* curves = figure(plan, "curves_fc20_200kpa");
  ASSERT_NE(curves, nullptr);
  ASSERT_EQ(curves->panels.size(), 2u);
  // Per run: the total on top, then C-C, C-F and F-F below, in one colour.
  ASSERT_EQ(curves->series.size(), 8u);
  EXPECT_EQ(curves->series[0].panel, 0u);
  EXPECT_EQ(curves->series[0].x.back(), 20.0);  // percent
  EXPECT_EQ(curves->series[0].y, runs[0].stress_ratio);
  for (std::size_t k = 1; k <= 3; ++k) {
    EXPECT_EQ(curves->series[k].panel, 1u);
    EXPECT_EQ(curves->series[k].colour_key, curves->series[0].colour_key);
  }
  EXPECT_EQ(curves->series[1].y, runs[0].stress_ratio_cc);
  EXPECT_EQ(curves->series[2].style, Series::Style::dashed);
  // F-F thinned to points, keeping the first and the last.
  EXPECT_EQ(curves->series[3].style, Series::Style::points);
  EXPECT_LT(curves->series[3].x.size(), 80u);
  EXPECT_EQ(curves->series[3].x.front(), 0.0);
  EXPECT_EQ(curves->series[3].y.back(), runs[0].stress_ratio_ff.back());
  EXPECT_NE(curves->series[4].colour_key, curves->series[0].colour_key);

  // The networks table: the runs with fines, shares of the three's sum.
  const TextTable* table = nullptr;
  for (const TextTable& t : plan.tables)
    if (t.title == "Contact networks at the peak") table = &t;
  ASSERT_NE(table, nullptr);
  ASSERT_EQ(table->rows.size(), 2u);
  const double sum = at.cc + at.cf + at.ff;
  EXPECT_EQ(table->rows[0][6], number(at.cc));
  EXPECT_EQ(table->rows[0][9], number(100 * at.cc / sum, 3) + "%");
}

TEST(ConvergencePlan, ATestOfManyRunsShowsOneSeedPerGroup) {
  // 5 cells x 3 seeds: 15 runs, more than a legend holds; one per cell.
  std::vector<ConvergenceRun> runs;
  for (int c = 0; c < 5; ++c)
    for (int seed = 0; seed < 3; ++seed) runs.push_back(with_curves(runs.size(), 100, 4 + 2 * c, 0));
  const ConvergencePlan plan = convergence_plan(runs, group_convergence_runs(runs, 0.01), {});
  const Figure* curves = figure(plan, "curves_fc0_100kpa");
  ASSERT_NE(curves, nullptr);
  EXPECT_EQ(curves->series.size(), 5u);
  EXPECT_NE(curves->caption.find("(5 of 15 runs)"), std::string::npos) << curves->caption;
}

TEST(ConvergencePlan, SaysWhatItCannotDraw) {
  const std::vector<ConvergenceRun> runs = {run(0, 0.0, 100, 1e-3, 8, 1.0)};
  const ConvergencePlan plan = convergence_plan(runs, group_convergence_runs(runs, 0.01), {});
  EXPECT_TRUE(plan.figures.empty());
  EXPECT_EQ(plan.not_drawn.size(), 3u);  // rate, size and curves
  EXPECT_EQ(plan.tables.size(), 3u);     // no networks table: no fines
}

}  // namespace
}  // namespace triax::report
