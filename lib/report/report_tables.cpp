#include "report/report_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "fit/criteria.hpp"
#include "report/study_figures.hpp"
#include "report/subnetwork_shares.hpp"

namespace triax::report {
namespace {

constexpr double kPa = 1e3;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
// The reference study's goal (README, "How close to the paper"): every peak
// within 0.05 of the published Eq. 10.
constexpr double kEq10Goal = 0.05;


std::string with_error(const FitParameter& p) { return number(p.value, 5) + " ± " + number(p.stderr_, 2); }

std::string percent(double f) { return number(100 * f, 3) + "%"; }

// "[k]". Built by appending: GCC 12's -Wrestrict misfires on
// "literal" + std::string temporaries (GCC bug 105329).
std::string bracketed(long k) {
  std::string s = "[";
  s += std::to_string(k);
  s += "]";
  return s;
}

TextTable inputs_table(const StudyInputs& study) {
  TextTable t{"Inputs (provenance)", {"[k]", "program", "version", "hash (XXH3-64)", "file"}, {}, ""};
  for (const InputArtifact& a : study.files)
    t.rows.push_back({bracketed(long(a.index)), a.program, a.program_version, a.hash, a.path});
  t.note = "Every number of this run below is followed by [k], the input it was read from.";
  return t;
}

// e0: the state nearest 10 kPa among the packs and consolidation rows of
// this fines content; value, pressure (Pa) and input.
struct AtPressure {
  double value = nan, pressure = nan;
  long input = -1;
};
AtPressure initial_void_ratio(const StudyInputs& study, double fines, double tolerance) {
  AtPressure best;
  const auto consider = [&](double value, double pressure, std::size_t input) {
    if (std::isnan(best.pressure) || std::abs(std::log(pressure / 10e3)) < std::abs(std::log(best.pressure / 10e3)))
      best = {value, pressure, static_cast<long>(input)};
  };
  for (const ConsolidationRun& c : study.consolidations)
    if (std::abs(c.fines_content - fines) <= tolerance) {
      const std::vector<double> p = c.path.column("pressure"), e = c.path.column("void_ratio");
      for (std::size_t i = 0; i < p.size(); ++i) consider(e[i], p[i], c.input);
    }
  for (const PackRun& p : study.packs)
    if (std::abs(p.fines_content - fines) <= tolerance) consider(p.void_ratio, p.confining_pressure, p.input);
  return best;
}

const ConsolidationRun* consolidation_at(const StudyInputs& study, double fines, double tolerance) {
  for (const ConsolidationRun& c : study.consolidations)
    if (std::abs(c.fines_content - fines) <= tolerance) return &c;
  return nullptr;
}

const ShearRun* shear_near(const StudyInputs& study, double fines, double pressure_kpa, double tolerance) {
  for (const ShearRun& s : study.shears)
    if (std::abs(s.fines_content - fines) <= tolerance &&
        std::abs(s.confining_pressure / kPa - pressure_kpa) <= 1e-6 * pressure_kpa)
      return &s;
  return nullptr;
}

TextTable specimens_table(const StudyInputs& study, const Published& published, double tolerance,
                          std::vector<ComparedValue>& compared) {
  TextTable t{"Specimens beside Table 3",
              {"f_c", "coarse (run)", "coarse (paper)", "fine (run)", "fine (paper)", "e0 (run)", "at", "e0 (paper, 10 kPa)",
               "e0 (triax at the paper's counts)", "L / d_max there"},
              {},
              "Particle counts from each consolidation's first state (or the pack); e0 is the void ratio of the "
              "state nearest 10 kPa. The paper's specimens hold 14,000-41,000 particles; smaller cells give "
              "other void ratios. The last two columns are triax's packs of the paper's own specimens at 10 kPa "
              "(golden/table3.csv, compiled in; pipeline/table3.sh makes it)."};
  for (const Table3Row& row : published.table3) {
    const ConsolidationRun* c = consolidation_at(study, row.fines_content, tolerance);
    const AtPressure e0 = initial_void_ratio(study, row.fines_content, tolerance);
    std::string coarse = kNone, fine = kNone;
    if (c) {
      coarse = std::to_string(c->coarse) + " [" + std::to_string(c->input) + "]";
      fine = std::to_string(c->fine) + " [" + std::to_string(c->input) + "]";
    } else {
      for (const PackRun& p : study.packs)
        if (std::abs(p.fines_content - row.fines_content) <= tolerance) {
          coarse = std::to_string(p.coarse) + " [" + std::to_string(p.input) + "]";
          fine = std::to_string(p.fine) + " [" + std::to_string(p.input) + "]";
        }
    }
    std::string measured = kNone, cell = kNone;
    for (const Table3Measured& m : published.table3_measured)
      if (m.coarse == row.coarse && m.fine == row.fine) {
        measured = number(m.void_ratio, 3);
        cell = number(m.cell_over_d_max, 3);
      }
    t.rows.push_back({percent(row.fines_content), coarse, std::to_string(row.coarse), fine, std::to_string(row.fine),
                      cited(e0.value, e0.input), std::isnan(e0.pressure) ? kNone : number(e0.pressure / kPa) + " kPa",
                      number(row.initial_void_ratio, 3), measured, cell});
    compared.push_back({"initial_void_ratio", row.fines_content, 10, row.initial_void_ratio, e0.value, e0.input});
  }
  return t;
}

// This run's value of a quoted quantity, with its input.
AtPressure run_value(const StudyInputs& study, const Quote& q, double tolerance) {
  // The sub-network quotes in the paper's own form (subnetwork_shares.hpp).
  if (q.quantity == "peak_stress_ratio" || q.quantity == "stress_ratio_cf_at_peak" ||
      q.quantity == "stress_ratio_cf_share_at_peak") {
    const ShearRun* s = shear_near(study, q.fines_content, q.confining_pressure_kpa, tolerance);
    if (!s) return {};
    if (q.quantity == "peak_stress_ratio") return {s->peak_stress_ratio, s->confining_pressure, long(s->input)};
    if (s->history.rows() == 0) return {nan, s->confining_pressure, long(s->input)};
    const SubnetworkShares at = paper_subnetwork_ratios(*s);
    return {q.quantity == "stress_ratio_cf_at_peak" ? at.cf : at.share("cf"), s->confining_pressure,
            long(s->input)};
  }
  const ConsolidationRun* c = consolidation_at(study, q.fines_content, tolerance);
  if (!c || !c->path.has(q.quantity)) return {};
  const std::vector<double> p = c->path.column("pressure"), v = c->path.column(q.quantity);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (std::abs(p[i] / kPa - q.confining_pressure_kpa) <= 1e-6 * q.confining_pressure_kpa)
      return {v[i], p[i], long(c->input)};
  return {};
}

TextTable quotes_table(const StudyInputs& study, const Published& published, double tolerance,
                       std::vector<ComparedValue>& compared) {
  TextTable t{"Numbers the paper quotes",
              {"quantity", "f_c", "σ_c (kPa)", "paper", "this run", "where in the paper"},
              {},
              "\"—\": this run has no test at that fines content and pressure."};
  for (const Quote& q : published.quotes) {
    const AtPressure v = run_value(study, q, tolerance);
    t.rows.push_back({q.quantity, percent(q.fines_content), number(q.confining_pressure_kpa),
                      (q.relation == Quote::Relation::at_least ? "> " : "≈ ") + number(q.value, 3),
                      cited(v.value, v.input), q.source});
    compared.push_back({q.quantity, q.fines_content, q.confining_pressure_kpa, q.value, v.value, v.input});
  }
  return t;
}

TextTable peaks_table(const StudyInputs& study) {
  std::set<double> pressures;
  std::vector<double> fines;
  for (const ShearRun& s : study.shears) {
    pressures.insert(s.confining_pressure);
    if (fines.empty() || fines.back() != s.fines_content) fines.push_back(s.fines_content);
  }
  TextTable t{"Peak stress ratios of this run", {"f_c"}, {}, "Rows: fines content; columns: confining pressure."};
  for (double p : pressures) t.columns.push_back(number(p / kPa) + " kPa");
  for (double f : fines) {
    std::vector<std::string> row = {percent(f)};
    for (double p : pressures) {
      std::string cell = kNone;
      for (const ShearRun& s : study.shears)
        if (s.fines_content == f && s.confining_pressure == p) cell = cited(s.peak_stress_ratio, long(s.input));
      row.push_back(cell);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

// Each peak beside the published Eq. 10 at its (f_c, sigma_c): the
// distance to the paper point by point, and its largest and mean size.
TextTable eq10_distance_table(const StudyInputs& study, const Published& published) {
  const Eq10Published& e = published.eq10;
  const double q[fit::Eq10::kParameters] = {e.A, e.a_f_kpa, e.b_f_kpa, e.c_f, e.eta_f};
  TextTable t{"Peaks beside the published Eq. 10",
              {"f_c", "σ_c (kPa)", "peak η (this run)", "Eq. 10 (paper)", "difference"},
              {},
              ""};
  double largest = 0.0, sum = 0.0;
  std::size_t within = 0;
  for (const ShearRun& s : study.shears) {
    const double paper = fit::Eq10::stress_ratio(q, s.fines_content, s.confining_pressure / kPa);
    const double d = s.peak_stress_ratio - paper;
    largest = std::max(largest, std::abs(d));
    sum += std::abs(d);
    if (std::abs(d) <= kEq10Goal) ++within;
    t.rows.push_back({percent(s.fines_content), number(s.confining_pressure / kPa),
                      cited(s.peak_stress_ratio, long(s.input)), number(paper, 4), signed_number(d)});
  }
  if (!study.shears.empty())
    t.note = "Eq. 10 with the published parameters (Sec. 3.3) at each test's own f_c and σ_c. " +
             std::to_string(within) + " of " + std::to_string(study.shears.size()) + " peaks are within " +
             number(kEq10Goal, 2) + " of it; the largest distance is " + number(largest, 3) + ", the mean " +
             number(sum / static_cast<double>(study.shears.size()), 3) + ".";
  return t;
}

TextTable eq9_table(const FitRun& fit) {
  TextTable t{"Eq. 9 per fines content", {"f_c", "A1", "p1 (kPa)", "η0", "R²"}, {}, ""};
  const std::string k = " [" + std::to_string(fit.input) + "]";
  for (const Eq9Group& g : fit.eq9)
    t.rows.push_back({percent(g.fines_content), with_error(g.A1), with_error(g.p1_kpa), with_error(g.eta0),
                      number(g.r2, 4) + k});
  std::string undetermined;
  for (double f : fit.undetermined_fines) undetermined += (undetermined.empty() ? "" : ", ") + percent(f);
  t.note = "Values ± one standard error. The paper reports R² > 0.98 for every fines content (Sec. 3.3)." +
           (undetermined.empty() ? std::string() : " Not determined by this run's peaks: f_c = " + undetermined + ".");
  return t;
}

TextTable eq10_table(const FitRun& fit, const Published& published) {
  TextTable t{"Eq. 10 beside the published fit", {"parameter", "this run", "paper (Sec. 3.3)"}, {}, ""};
  const Eq10Published& e = published.eq10;
  const std::string k = " [" + std::to_string(fit.input) + "]";
  if (!fit.eq10) {
    t.note = "Eq. 10 was not fitted: " + fit.eq10_skipped;
    for (const auto& [name, v] : {std::pair{"A", e.A}, std::pair{"a_f (kPa)", e.a_f_kpa},
                                  std::pair{"b_f (kPa)", e.b_f_kpa}, std::pair{"c_f", e.c_f},
                                  std::pair{"η_f", e.eta_f}, std::pair{"R²", e.r2}})
      t.rows.push_back({name, kNone, number(v, 4)});
    return t;
  }
  const Eq10Result& r = *fit.eq10;
  t.rows = {{"A", with_error(r.A) + k, number(e.A, 4)},
            {"a_f (kPa)", with_error(r.a_f_kpa) + k, number(e.a_f_kpa, 4)},
            {"b_f (kPa)", with_error(r.b_f_kpa) + k, number(e.b_f_kpa, 4)},
            {"c_f", with_error(r.c_f) + k, number(e.c_f, 4)},
            {"η_f", with_error(r.eta_f) + k, number(e.eta_f, 4)},
            {"R²", number(r.r2, 4) + k, number(e.r2, 4)},
            {"points", std::to_string(r.points) + k, "70"}};
  t.note = "η_p = A exp(-σ_c / (a_f f_c + b_f)) + c_f f_c + η_f, σ_c in kPa, f_c a fraction (PHYSICS.md's "
           "corrected form). This run's values ± one standard error.";
  return t;
}

}  // namespace

const char* const kNone = "—";

std::string number(double v, int significant) {
  if (!std::isfinite(v)) return kNone;
  char text[48];
  std::snprintf(text, sizeof text, "%.*g", significant, v);
  return text;
}

std::string signed_number(double v, int decimals) {
  if (!std::isfinite(v)) return kNone;
  char text[48];
  std::snprintf(text, sizeof text, "%+.*f", decimals, v);
  return text;
}

std::string cited(double value, long input, int significant) {
  if (!std::isfinite(value)) return kNone;
  return number(value, significant) + (input >= 0 ? " [" + std::to_string(input) + "]" : "");
}

// Each peak beside the reference study's at the same (f_c, sigma_c)
// (golden/reference/peaks.csv): how far a cheaper run (the demo) is from
// the tier measured to be near converged.
TextTable reference_distance_table(const StudyInputs& study, const Published& published, double fines_tolerance) {
  TextTable t{"Peaks beside the reference study",
              {"f_c", "σ_c (kPa)", "peak η (this run)", "peak η (reference)", "difference"},
              {},
              ""};
  double largest = 0.0, sum = 0.0, signed_sum = 0.0;
  for (const ShearRun& s : study.shears)
    for (const ReferencePeak& r : published.reference_peaks)
      if (std::abs(r.fines_content - s.fines_content) <= fines_tolerance &&
          std::abs(r.confining_pressure_kpa * kPa - s.confining_pressure) <= 1e-6 * s.confining_pressure) {
        const double d = s.peak_stress_ratio - r.peak_stress_ratio;
        largest = std::max(largest, std::abs(d));
        sum += std::abs(d);
        signed_sum += d;
        t.rows.push_back({percent(s.fines_content), number(s.confining_pressure / kPa),
                          cited(s.peak_stress_ratio, long(s.input)), number(r.peak_stress_ratio, 4),
                          signed_number(d)});
        break;
      }
  const std::string source =
      "The reference study (pipeline/reference.yaml; its peaks in golden/reference/peaks.csv, compiled in) "
      "at the same fines content and pressure. ";
  if (t.rows.empty()) {
    t.note = source + "No test of this run shares a fines content and pressure with it.";
  } else {
    const double n = static_cast<double>(t.rows.size());
    t.note = source + std::to_string(t.rows.size()) + " of " + std::to_string(study.shears.size()) +
             " tests have a match; the largest distance is " + number(largest, 3) + ", the mean " +
             number(sum / n, 3) + " (signed: " + signed_number(signed_sum / n) + ").";
  }
  return t;
}

ReportTables report_tables(const StudyInputs& study, const Published& published, double fines_tolerance) {
  ReportTables r;
  r.tables.push_back(specimens_table(study, published, fines_tolerance, r.compared));
  if (!study.shears.empty()) {
    r.tables.push_back(peaks_table(study));
    r.tables.push_back(eq10_distance_table(study, published));
    if (!published.reference_peaks.empty())
      r.tables.push_back(reference_distance_table(study, published, fines_tolerance));
  }
  r.tables.push_back(quotes_table(study, published, fines_tolerance, r.compared));
  if (study.fit) {
    r.tables.push_back(eq10_table(*study.fit, published));
    r.tables.push_back(eq9_table(*study.fit));
  }
  r.tables.push_back(inputs_table(study));
  return r;
}

std::string peaks_csv(const StudyInputs& study) {
  std::string csv = std::string(kPeaksCsvHeader) + "\n";
  char line[160];
  for (const ShearRun& s : study.shears) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", s.fines_content, s.confining_pressure / kPa,
                  s.peak_stress_ratio, s.peak_axial_strain);
    csv += line;
  }
  return csv;
}

}  // namespace triax::report
