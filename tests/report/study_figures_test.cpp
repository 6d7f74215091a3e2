// The study's figures built from a study in memory: which figures, which
// series, and the numbers in them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "report/study_figures.hpp"
#include "synthetic_study.hpp"

namespace triax::report {
namespace {

const Figure& find(const FigurePlan& plan, const std::string& name) {
  const auto it = std::find_if(plan.figures.begin(), plan.figures.end(), [&](const Figure& f) { return f.name == name; });
  if (it == plan.figures.end()) throw std::runtime_error("no figure " + name);
  return *it;
}

TEST(StudyFigures, NearestOnLogScaleAndLabels) {
  EXPECT_EQ(nearest_on_log_scale({50, 100, 200, 400}, 20), 50);
  EXPECT_EQ(nearest_on_log_scale({50, 100, 200, 400}, 200), 200);
  EXPECT_EQ(nearest_on_log_scale({10, 1000}, 100), 10);  // a tie on the log scale goes to the smaller
  EXPECT_EQ(nearest_on_log_scale({10, 30}, 20), 30);     // log: 20 is nearer 30 than 10
  EXPECT_EQ(fines_label(0.05), "f_c = 5%");
  EXPECT_EQ(fines_label(0.125), "f_c = 12.5%");
  EXPECT_EQ(fines_label(0.0), "f_c = 0%");
}

TEST(StudyFigures, ConsolidationAndShearFiguresWithoutMicroOrFit) {
  const StudyInputs study = testing::synthetic_study({0.0, 0.1, 0.2}, {20, 50, 200, 1000});
  const FigurePlan plan = study_figures(study, published(), FigureSettings{});
  // e-p, e*-p: one curve per f_c; fines rattlers: the two with fines.
  EXPECT_EQ(find(plan, "fig05_void_ratio").series.size(), 3u);
  EXPECT_EQ(find(plan, "fig07_skeleton_void_ratio").series.size(), 3u);
  EXPECT_EQ(find(plan, "fig08_fines_rattlers").series.size(), 2u);
  // e and e* at 20 and 1000 kPa, each with a point per f_c.
  const Figure& fig9 = find(plan, "fig09_void_ratios_vs_fines");
  ASSERT_EQ(fig9.series.size(), 4u);
  EXPECT_EQ(fig9.series[0].title, "e, 20 kPa");
  EXPECT_EQ(fig9.series[0].x, (std::vector<double>{0, 10, 20}));
  EXPECT_DOUBLE_EQ(fig9.series[0].y[1], 0.7 - 0.05 - 0.01 * std::log10(20.0));
  // Fig. 10 at exactly 20 and 200 kPa: two panels, one curve per f_c in each.
  const Figure& fig10 = find(plan, "fig10_stress_ratio_200kpa");
  ASSERT_EQ(fig10.panels.size(), 2u);
  EXPECT_EQ(fig10.series_in_panel(0), 3u);
  EXPECT_EQ(fig10.series_in_panel(1), 3u);
  EXPECT_DOUBLE_EQ(fig10.series[0].x.back(), 5.0);  // axial strain in %
  EXPECT_NO_THROW(find(plan, "fig10_stress_ratio_20kpa"));
  // Fig. 3: the 20 % test at 200 kPa, walls and contacts, q above and p below.
  const Figure& fig3 = find(plan, "fig03_wall_and_contact_stress");
  ASSERT_EQ(fig3.series.size(), 4u);
  EXPECT_EQ(fig3.series_in_panel(0), 2u);
  EXPECT_NE(fig3.title.find("20%"), std::string::npos) << fig3.title;
  EXPECT_NE(fig3.title.find("200 kPa"), std::string::npos) << fig3.title;
  const ShearRun& test = study.shears.back();  // sorted: f_c 20 %, then 1000 kPa last
  EXPECT_EQ(test.confining_pressure, 1000e3);
  EXPECT_DOUBLE_EQ(fig3.series[2].y[0], 200.0);  // p at the start: sigma_c, in kPa
  EXPECT_DOUBLE_EQ(fig3.series[1].y[4], 0.99 * fig3.series[0].y[4]);
  // Fig. 12 without a fit: the points only, at every pressure.
  const Figure& fig12 = find(plan, "fig12_peak_stress_ratio");
  ASSERT_EQ(fig12.series.size(), 3u);
  EXPECT_EQ(fig12.series[2].x, (std::vector<double>{20, 50, 200, 1000}));
  EXPECT_DOUBLE_EQ(fig12.series[2].y[1], testing::synthetic_peak(0.2, 50));
  // Figs. 14 at (5 % -> 10 %, 20 %) x (20, 200 kPa), with the f_c = 0 reference.
  const Figure& fig14 = find(plan, "fig14_subnetworks_fc20_200kpa");
  ASSERT_EQ(fig14.series.size(), 6u);
  EXPECT_EQ(fig14.series.back().title, "all contacts, f_c = 0%");
  EXPECT_NO_THROW(find(plan, "fig14_subnetworks_fc10_20kpa"));
  // Fig. 15 in the paper's form: the von Mises columns at the peak row
  // (axial strain 0.02), C-C, C-F, F-F ratios then shares, per chosen f_c
  // (10 % and 20 %), then the paper's C-F values and shares.
  const Figure& fig15 = find(plan, "fig15_subnetworks_at_peak");
  ASSERT_EQ(fig15.series.size(), 2 * 6u + 2);
  EXPECT_EQ(fig15.series[1].title, "C-F, f_c = 10%");
  EXPECT_DOUBLE_EQ(fig15.series[1].y[0], 0.16 * testing::synthetic_peak(0.1, 20));
  EXPECT_EQ(fig15.series[4].panel, 1u);
  EXPECT_DOUBLE_EQ(fig15.series[4].y[0], 100 * 0.16 / (0.82 + 0.16 + 0.02));
  EXPECT_EQ(fig15.series[12].title, "paper, C-F, f_c = 20%");
  EXPECT_EQ(fig15.series[12].x, (std::vector<double>{10, 1000}));
  ASSERT_EQ(fig15.series[13].y.size(), 2u);
  EXPECT_DOUBLE_EQ(fig15.series[13].y[0], 14.6);
  EXPECT_DOUBLE_EQ(fig15.series[13].y[1], 21.1);
  // Nothing without its artifacts, and the report says so.
  for (const Figure& f : plan.figures) EXPECT_NE(f.name.rfind("fig06", 0), 0u) << f.name;
  EXPECT_EQ(plan.not_drawn.size(), 2u);  // Fig. 6 (micro) and Figs. 17, 18 (fit)
}

TEST(StudyFigures, FitFiguresFollowTheFit) {
  StudyInputs study = testing::synthetic_study({0.0, 0.1}, {20, 50, 200, 1000});
  FitRun fit;
  fit.input = 99;
  fit.eq9 = {{0.0, {-0.3, 0.01}, {250, 10}, {1.2, 0.01}, 0.99}, {0.1, {-0.3, 0.01}, {200, 10}, {1.3, 0.01}, 0.99}};
  fit.eq10 = Eq10Result{{-0.3, 0.01}, {-500, 20}, {250, 5}, {1.0, 0.01}, {1.2, 0.01}, 0.99, 8};
  study.fit = fit;
  const FigurePlan plan = study_figures(study, published(), FigureSettings{});
  const Figure& fig12 = find(plan, "fig12_peak_stress_ratio");
  ASSERT_EQ(fig12.series.size(), 4u);  // 2 sets of points + 2 Eq. 9 curves
  EXPECT_DOUBLE_EQ(fig12.series[3].x.front(), 20);
  EXPECT_DOUBLE_EQ(fig12.series[3].x.back(), 1000);
  EXPECT_NEAR(fig12.series[3].y.front(), -0.3 * std::exp(-20.0 / 200) + 1.3, 1e-12);
  EXPECT_EQ(fig12.series[3].colour_key, "f_c = 10%");  // the colour of its points
  const Figure& fig17 = find(plan, "fig17_eq9_parameters");
  EXPECT_EQ(fig17.series.size(), 6u);  // fits, published and this run's Eq. 10 lines, in 2 panels
  EXPECT_EQ(fig17.series[0].y_error, (std::vector<double>{10, 10}));
  EXPECT_DOUBLE_EQ(fig17.series[2].y[1], 30 * -591.0 / 100 + 247);  // published p1 at 30 %
  const Figure& fig18 = find(plan, "fig18_eq10_surface");
  ASSERT_EQ(fig18.series.size(), 2u);
  EXPECT_TRUE(fig18.three_d);
  EXPECT_EQ(fig18.series[0].x.size(), fig18.series[0].grid_rows * 25);
  EXPECT_EQ(fig18.series[1].z.size(), study.shears.size());
  EXPECT_TRUE(plan.not_drawn.size() == 1u) << "only Fig. 6 (no micro)";
}

TEST(StudyFigures, AFigureWithNothingToPlotIsListedNotDrawn) {
  const StudyInputs study = testing::synthetic_study({0.0}, {20, 200});  // no fines anywhere
  const FigurePlan plan = study_figures(study, published(), FigureSettings{});
  for (const Figure& f : plan.figures) EXPECT_NE(f.name, "fig08_fines_rattlers");
  const auto listed = [&](const std::string& what) {
    for (const std::string& n : plan.not_drawn)
      if (n.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(listed("Fig. 8: share of fines that are rattlers: nothing to plot"));
  EXPECT_TRUE(listed("Figs. 14, 15: need shear tests with fines"));
}

}  // namespace
}  // namespace triax::report
