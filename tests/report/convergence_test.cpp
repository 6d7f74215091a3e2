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

TEST(ConvergencePlan, SaysWhatItCannotDraw) {
  const std::vector<ConvergenceRun> runs = {run(0, 0.0, 100, 1e-3, 8, 1.0)};
  const ConvergencePlan plan = convergence_plan(runs, group_convergence_runs(runs, 0.01), {});
  EXPECT_TRUE(plan.figures.empty());
  EXPECT_EQ(plan.not_drawn.size(), 2u);
}

}  // namespace
}  // namespace triax::report
