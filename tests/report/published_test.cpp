// The study's numbers compiled in from data/, and the parsers' errors.
#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "report/published.hpp"

namespace triax::report {
namespace {

TEST(Published, CompiledInDataMatchTheStudy) {
  const Published& p = published();
  ASSERT_EQ(p.table3.size(), 7u);  // 0 to 30 % in steps of 5 %
  EXPECT_DOUBLE_EQ(p.table3[0].fines_content, 0.0);
  EXPECT_EQ(p.table3[0].total, 14169);
  EXPECT_DOUBLE_EQ(p.table3[1].initial_void_ratio, 0.573);
  EXPECT_EQ(p.table3[4].coarse + p.table3[4].fine, p.table3[4].total);  // 1839 + 29408
  EXPECT_DOUBLE_EQ(p.eq10.A, -0.274);
  EXPECT_DOUBLE_EQ(p.eq10.a_f_kpa, -591);
  EXPECT_DOUBLE_EQ(p.eq10.eta_f, 1.178);
  ASSERT_FALSE(p.quotes.empty());
  bool found = false;
  for (const Quote& q : p.quotes)
    if (q.quantity == "peak_stress_ratio" && q.fines_content == 0.2 && q.confining_pressure_kpa == 20) {
      EXPECT_DOUBLE_EQ(q.value, 1.13);
      found = true;
    }
  EXPECT_TRUE(found) << "Sec. 3.2: f_c 20 % at 20 kPa peaks at 1.13";
}

TEST(Published, EveryRowOfTable3AddsUp) {
  for (const Table3Row& r : published().table3) EXPECT_EQ(r.coarse + r.fine, r.total) << r.fines_content;
}

TEST(Published, ParseErrorsNameFileAndLine) {
  const std::string header = "quantity,fines_content,confining_pressure_kpa,value,relation,source\n";
  try {
    parse_quotes(header + "peak_stress_ratio,0.1,20,abc,approx,Sec. 3\n", "quotes.csv");
    FAIL() << "a non-number parsed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quotes.csv:2: value = \"abc\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_quotes(header + "peak_stress_ratio,0.1,20,1.1,roughly,Sec. 3\n", "q"), InputError);
  EXPECT_THROW(parse_quotes(header + "peak_stress_ratio,0.1,20\n", "q"), InputError);
  EXPECT_THROW(parse_quotes("a,b\n", "q"), InputError);
  EXPECT_THROW(parse_eq10("A: -0.27\n", "eq10.yaml"), InputError);  // a_f_kpa missing
  EXPECT_THROW(parse_table3("fines_content,total_particles\n", "t3.csv"), InputError);
  const std::vector<Quote> q = parse_quotes(header + "\nrattler_fraction_fines,0.05,1000,0.9,at_least,Fig. 8\n", "q");
  ASSERT_EQ(q.size(), 1u);  // blank lines are skipped
  EXPECT_EQ(q[0].relation, Quote::Relation::at_least);
}

// golden/table3.csv (triax's packs at Table 3's counts): its columns, and
// each compiled-in row is one of Table 3's specimens with the paper's e0.
TEST(Published, MeasuredTable3ParsesAndMatchesThePapersSpecimens) {
  const std::string header =
      "fines_content,coarse_count,fine_count,cell_over_d_max,void_ratio,void_ratio_paper,steps,seed,size_spread\n";
  const auto rows = parse_table3_measured(header + "0.049937,3775,12699,14.9,0.58,0.573,310000,1,0\n", "t.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].fine, 12699);
  EXPECT_DOUBLE_EQ(rows[0].void_ratio, 0.58);
  EXPECT_EQ(rows[0].steps, 310000);
  EXPECT_THROW(parse_table3_measured("fines_content,coarse_count\n", "t.csv"), InputError);
  for (const Table3Measured& m : published().table3_measured) {
    bool found = false;
    for (const Table3Row& r : published().table3)
      if (r.coarse == m.coarse && r.fine == m.fine) {
        found = true;
        EXPECT_EQ(m.void_ratio_paper, r.initial_void_ratio);
      }
    EXPECT_TRUE(found) << m.coarse << " + " << m.fine;
  }
}

}  // namespace
}  // namespace triax::report
