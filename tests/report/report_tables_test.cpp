// The comparison tables and the page: the right numbers beside the right
// published ones, each cited by its input.
#include <gtest/gtest.h>

#include <cmath>

#include "report/report_page.hpp"
#include "report/report_tables.hpp"
#include "synthetic_study.hpp"

namespace triax::report {
namespace {

const TextTable& table(const ReportTables& t, const std::string& title) {
  for (const TextTable& x : t.tables)
    if (x.title == title) return x;
  throw std::runtime_error("no table " + title);
}

TEST(ReportTables, RunValuesBesideThePapersWithTheirInputs) {
  const StudyInputs study = testing::synthetic_study({0.0, 0.2}, {10, 20, 200});
  const ReportTables t = report_tables(study, published(), 0.01);
  // Table 3's e0: f_c = 20 % consolidation (input 1), its 10 kPa row.
  bool e0 = false, quote = false, missing = false;
  for (const ComparedValue& c : t.compared) {
    if (c.quantity == "initial_void_ratio" && c.fines_content == 0.2) {
      EXPECT_DOUBLE_EQ(c.run, 0.7 - 0.1 - 0.01);
      EXPECT_EQ(c.input, 1);
      EXPECT_DOUBLE_EQ(c.published, 0.392);
      e0 = true;
    }
    if (c.quantity == "peak_stress_ratio" && c.fines_content == 0.2 && c.confining_pressure_kpa == 20) {
      EXPECT_DOUBLE_EQ(c.run, testing::synthetic_peak(0.2, 20));
      EXPECT_EQ(c.input, 2 + 3 + 1);  // 2 consolidations, 3 tests at f_c 0, then 20 kPa
      quote = true;
    }
    if (c.quantity == "peak_stress_ratio" && c.fines_content == 0.25) {
      EXPECT_TRUE(std::isnan(c.run));  // no f_c = 25 % test here
      EXPECT_EQ(c.input, -1);
      missing = true;
    }
  }
  EXPECT_TRUE(e0 && quote && missing);
  const TextTable& peaks = table(t, "Peak stress ratios of this run");
  ASSERT_EQ(peaks.rows.size(), 2u);
  EXPECT_EQ(peaks.columns, (std::vector<std::string>{"f_c", "10 kPa", "20 kPa", "200 kPa"}));
  EXPECT_EQ(peaks.rows[1][2], cited(testing::synthetic_peak(0.2, 20), 6));
  EXPECT_EQ(cited(0.57312, 4), "0.5731 [4]");
  EXPECT_EQ(cited(std::nan(""), 4), "—");
  const TextTable& inputs = table(t, "Inputs (provenance)");
  EXPECT_EQ(inputs.rows.size(), study.files.size());
  EXPECT_EQ(inputs.rows[0][3], "00c0");
}

// Fig. 15's quotes are in the paper's form (Eqs. 6-8): the von Mises
// column at the peak row and its share of the three networks' sum, not
// the axial-deviator column (0.15 eta in the synthetic study).
TEST(ReportTables, SubnetworkQuotesAreInThePapersForm) {
  const StudyInputs study = testing::synthetic_study({0.2}, {10, 1000});
  const ReportTables t = report_tables(study, published(), 0.01);
  int seen = 0;
  for (const ComparedValue& c : t.compared) {
    if (c.quantity == "stress_ratio_cf_at_peak" && c.confining_pressure_kpa == 10) {
      EXPECT_DOUBLE_EQ(c.run, 0.16 * testing::synthetic_peak(0.2, 10));
      EXPECT_DOUBLE_EQ(c.published, 0.15);
      ++seen;
    }
    if (c.quantity == "stress_ratio_cf_share_at_peak" && c.confining_pressure_kpa == 1000) {
      EXPECT_DOUBLE_EQ(c.run, 0.16 / (0.82 + 0.16 + 0.02));
      EXPECT_DOUBLE_EQ(c.published, 0.211);
      EXPECT_EQ(c.input, 2);  // the consolidation, then 10 kPa, then 1000 kPa
      ++seen;
    }
  }
  EXPECT_EQ(seen, 2);
}

TEST(ReportTables, EveryPeakBesideThePublishedEq10) {
  const StudyInputs study = testing::synthetic_study({0.0, 0.2}, {10, 200});
  const ReportTables tables = report_tables(study, published(), 0.01);
  const TextTable& t = table(tables, "Peaks beside the published Eq. 10");
  ASSERT_EQ(t.rows.size(), 4u);
  // Eq. 10 by hand at f_c = 0.2, 200 kPa: A exp(-200 / (a_f 0.2 + b_f)) + c_f 0.2 + eta_f.
  const double paper = -0.274 * std::exp(-200.0 / (-591 * 0.2 + 247)) + 1.04 * 0.2 + 1.178;
  const std::vector<std::string>& row = t.rows[3];
  EXPECT_EQ(row[0], "20%");
  EXPECT_EQ(row[1], "200");
  EXPECT_NEAR(std::stod(row[3]), paper, 1e-3);
  EXPECT_NEAR(std::stod(row[4]), testing::synthetic_peak(0.2, 200) - paper, 1e-3);
  EXPECT_NE(t.note.find("of 4 peaks are within 0.05"), std::string::npos) << t.note;
}

// A run's peaks.csv read back as the reference (the round trip the
// compiled-in golden/reference/peaks.csv makes), and a run set beside it.
TEST(ReportTables, PeaksBesideTheReferenceStudy) {
  const StudyInputs reference = testing::synthetic_study({0.0, 0.2}, {20, 200});
  Published with_reference = published();
  with_reference.reference_peaks = parse_reference_peaks(peaks_csv(reference), "peaks.csv");
  ASSERT_EQ(with_reference.reference_peaks.size(), 4u);
  EXPECT_EQ(with_reference.reference_peaks[3].peak_stress_ratio, testing::synthetic_peak(0.2, 200));  // 17 digits
  EXPECT_EQ(with_reference.reference_peaks[3].confining_pressure_kpa, 200);
  EXPECT_EQ(with_reference.reference_peaks[3].peak_axial_strain, 0.02);
  // This run: f_c 0 and 20.1 % (within the tolerance) at 20 and 50 kPa, its peaks 0.1 higher.
  StudyInputs run = testing::synthetic_study({0.0, 0.201}, {20, 50});
  for (ShearRun& s : run.shears)
    s.peak_stress_ratio = testing::synthetic_peak(s.fines_content < 0.1 ? 0 : 0.2, s.confining_pressure / 1e3) + 0.1;
  const ReportTables tables = report_tables(run, with_reference, 0.01);
  const TextTable& t = table(tables, "Peaks beside the reference study");
  ASSERT_EQ(t.rows.size(), 2u);  // 50 kPa is not in the reference
  EXPECT_EQ(t.rows[1][0], "20.1%");
  EXPECT_EQ(t.rows[1][4], "+0.100");
  EXPECT_NE(t.note.find("2 of 4 tests have a match; the largest distance is 0.1, the mean 0.1 (signed: +0.100)"),
            std::string::npos)
      << t.note;
  // Without a blessed reference there is no such table.
  Published without = published();
  without.reference_peaks.clear();
  for (const TextTable& x : report_tables(run, without, 0.01).tables) EXPECT_NE(x.title, t.title);
}

TEST(ReportPage, MarkdownAndHtmlCarryTablesAndFigures) {
  ReportPage page;
  page.title = "t";
  page.tables.push_back({"T <1>", {"a|b", "c"}, {{"1", "x & y"}}, "note"});
  Figure f;
  f.name = "fig05_void_ratio";
  f.title = "Fig. 5";
  page.figures.push_back(f);
  page.not_drawn.push_back("Fig. 6: needs micro");
  const std::string md = page_markdown(page), html = page_html(page);
  EXPECT_NE(md.find("| a\\|b | c |"), std::string::npos) << md;
  EXPECT_NE(md.find("![Fig. 5](figures/fig05_void_ratio.svg)"), std::string::npos);
  EXPECT_NE(md.find("- Fig. 6: needs micro"), std::string::npos);
  EXPECT_NE(html.find("<h2>T &lt;1&gt;</h2>"), std::string::npos);
  EXPECT_NE(html.find("<td>x &amp; y</td>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"figures/fig05_void_ratio.svg\""), std::string::npos);
}

}  // namespace
}  // namespace triax::report
