#include "report/study_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "fit/criteria.hpp"
#include "io/artifact_file.hpp"
#include "report/subnetwork_shares.hpp"

namespace triax::report {
namespace {

constexpr double kPa = 1e3;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
const char* const kPressureLabel = "confining pressure σ_c (kPa)";
const char* const kAxialStrainLabel = "axial strain ε_a (%)";

std::string kpa_label(double pascals) {
  char text[32];
  std::snprintf(text, sizeof text, "%g kPa", pascals / kPa);
  return text;
}

std::vector<double> scaled(std::vector<double> v, double factor) {
  for (double& x : v) x *= factor;
  return v;
}

Figure figure(std::string name, std::string title, std::string caption, std::vector<Panel> panels) {
  Figure f;
  f.name = std::move(name);
  f.title = std::move(title);
  f.caption = std::move(caption);
  f.panels = std::move(panels);
  return f;
}

Panel panel(std::string x, std::string y, bool log_x = false) {
  Panel p;
  p.x.label = std::move(x);
  p.x.log = log_x;
  p.y.label = std::move(y);
  return p;
}

// Fig. 5, 7, 8: one consolidation column against pressure, per f_c.
Figure consolidation_figure(const StudyInputs& study, std::string name, std::string title, std::string caption,
                            const std::string& column, const std::string& y_label, bool skip_no_fines) {
  Figure f = figure(std::move(name), std::move(title), std::move(caption), {panel(kPressureLabel, y_label, true)});
  for (const ConsolidationRun& c : study.consolidations) {
    if (skip_no_fines && c.fine == 0) continue;
    f.series.push_back(make_series(fines_label(c.fines_content), Series::Style::linespoints,
                              scaled(c.path.column("pressure"), 1 / kPa), c.path.column(column)));
  }
  return f;
}

// Fig. 9: e and e* against f_c at the lowest and the highest pressure.
Figure void_ratio_vs_fines(const StudyInputs& study) {
  Figure f = figure("fig09_void_ratios_vs_fines", "Fig. 9: void ratio and skeleton void ratio against fines content",
                    "Global (e) and skeleton (e*, rattlers counted as voids) void ratios at the lowest and the "
                    "highest consolidation pressure.",
                    {panel("fines content f_c (%)", "void ratio")});
  double lowest = std::numeric_limits<double>::infinity(), highest = 0;
  for (const ConsolidationRun& c : study.consolidations)
    for (double p : c.path.column("pressure")) lowest = std::min(lowest, p), highest = std::max(highest, p);
  std::vector<double> pressures = {lowest};
  if (highest > lowest) pressures.push_back(highest);
  for (const double p : pressures)
    for (const auto& [column, symbol] : {std::pair{"void_ratio", "e"}, std::pair{"skeleton_void_ratio", "e*"}}) {
      Series s = make_series(std::string(symbol) + ", " + kpa_label(p),
                        std::string(symbol) == "e" ? Series::Style::linespoints : Series::Style::dashed, {}, {});
      for (const ConsolidationRun& c : study.consolidations) {
        const std::vector<double> at = c.path.column("pressure"), values = c.path.column(column);
        for (std::size_t i = 0; i < at.size(); ++i)
          if (at[i] == p) {
            s.x.push_back(100 * c.fines_content);
            s.y.push_back(values[i]);
          }
      }
      f.series.push_back(std::move(s));
    }
  return f;
}

// Fig. 6: share of particles by coordination number, per micro run, at
// the consolidated state nearest the chosen pressure.
Figure coordination_figure(const StudyInputs& study, double pressure_kpa) {
  Figure f = figure("fig06_coordination", "Fig. 6: distribution of coordination numbers",
                    "Share of all particles with each coordination number (walls included) in the consolidated "
                    "state nearest " +
                        kpa_label(pressure_kpa * kPa) + ".",
                    {panel("coordination number", "share of particles")});
  for (const MicroRun& m : study.micros) {
    const std::vector<double> strain = m.summary.column("axial_strain"),
                              pressure = m.summary.column("confining_pressure"),
                              fines = m.summary.column("fines_content");
    std::vector<double> consolidated;
    for (std::size_t i = 0; i < strain.size(); ++i)
      if (std::isnan(strain[i])) consolidated.push_back(pressure[i]);
    if (consolidated.empty()) continue;  // only shear states: nothing at rest
    const double p = nearest_on_log_scale(consolidated, pressure_kpa * kPa);
    for (std::size_t i = 0; i < strain.size(); ++i) {
      if (!std::isnan(strain[i]) || pressure[i] != p) continue;
      const core::Table h = io::read_table(m.path, m.groups[i] + "/coordination_histogram");
      const NamedTable histogram{h, m.path + ":" + m.groups[i] + "/coordination_histogram"};
      const std::vector<double> all = histogram.column("all");
      double total = 0;
      for (double n : all) total += n;
      f.series.push_back(make_series(fines_label(fines[i]) + ", " + kpa_label(p), Series::Style::linespoints,
                                histogram.column("coordination"), scaled(all, total > 0 ? 1 / total : nan)));
      break;
    }
  }
  return f;
}

std::vector<double> sheared_pressures(const StudyInputs& study) {
  std::set<double> set;
  for (const ShearRun& s : study.shears) set.insert(s.confining_pressure);
  return {set.begin(), set.end()};
}

// The shear at fines content f (within 1e-9: values come from the same
// list) and pressure p, or null.
const ShearRun* shear_at(const StudyInputs& study, double fines, double pressure) {
  for (const ShearRun& s : study.shears)
    if (s.fines_content == fines && s.confining_pressure == pressure) return &s;
  return nullptr;
}

// The fines contents of the shears, each once (exact values).
std::vector<double> sheared_fines(const StudyInputs& study) {
  std::set<double> set;
  for (const ShearRun& s : study.shears) set.insert(s.fines_content);
  return {set.begin(), set.end()};
}

std::vector<double> chosen_subnetwork_fines(const StudyInputs& study, const FigureSettings& settings) {
  std::vector<double> with_fines;
  for (double f : sheared_fines(study))
    if (f > 0) with_fines.push_back(f);
  std::set<double> chosen;
  if (with_fines.empty()) return {};
  for (double wanted : settings.subnetwork_fines) {
    double best = with_fines.front();
    for (double f : with_fines)
      if (std::abs(f - wanted) < std::abs(best - wanted)) best = f;
    chosen.insert(best);
  }
  return {chosen.begin(), chosen.end()};
}

std::vector<double> chosen_curve_pressures(const StudyInputs& study, const FigureSettings& settings) {
  const std::vector<double> available = sheared_pressures(study);
  std::set<double> chosen;
  for (double wanted : settings.curve_pressures_kpa) chosen.insert(nearest_on_log_scale(available, wanted * kPa));
  return {chosen.begin(), chosen.end()};
}

// Fig. 3: the stresses of one test from the walls (forces over areas) and
// from the contacts (the Love-Weber tensor of ball-ball and ball-wall
// contacts): quasi-static loading makes them equal, so the gap between
// them measures how far from quasi-static the test ran.
Figure wall_and_contact_stress(const ShearRun& s) {
  Figure f = figure("fig03_wall_and_contact_stress",
                    "Fig. 3: stresses from the walls and from the contacts, " + fines_label(s.fines_content) +
                        ", σ_c = " + kpa_label(s.confining_pressure),
                    "Deviator q (top) and mean stress p (bottom) along one test, from the wall forces (lines) and "
                    "from the contact force tensor (dashed); they coincide when the test is quasi-static.",
                    {panel(kAxialStrainLabel, "deviator q (kPa)"), panel(kAxialStrainLabel, "mean stress p (kPa)")});
  const std::vector<double> strain = scaled(s.history.column("axial_strain"), 100);
  f.series.push_back(make_series("q, walls", Series::Style::lines, strain, scaled(s.history.column("q"), 1 / kPa), 0));
  f.series.push_back(
      make_series("q, contacts", Series::Style::dashed, strain, scaled(s.history.column("q_contacts"), 1 / kPa), 0));
  f.series.push_back(make_series("p, walls", Series::Style::lines, strain, scaled(s.history.column("p"), 1 / kPa), 1));
  f.series.push_back(
      make_series("p, contacts", Series::Style::dashed, strain, scaled(s.history.column("p_contacts"), 1 / kPa), 1));
  return f;
}

// Fig. 10 at one pressure: stress ratio and volumetric strain per f_c.
Figure stress_ratio_curves(const StudyInputs& study, double pressure) {
  Figure f = figure("fig10_stress_ratio_" + kpa_stem(pressure),
                    "Fig. 10: stress ratio and volumetric strain, σ_c = " + kpa_label(pressure),
                    "Stress ratio q/p from the walls (top) and volumetric strain, contraction positive (bottom), "
                    "against axial strain, one curve per fines content.",
                    {panel(kAxialStrainLabel, "stress ratio η = q/p"), panel(kAxialStrainLabel, "volumetric strain ε_v (%)")});
  for (const ShearRun& s : study.shears) {
    if (s.confining_pressure != pressure) continue;
    const std::vector<double> strain = scaled(s.history.column("axial_strain"), 100);
    f.series.push_back(make_series(fines_label(s.fines_content), Series::Style::lines, strain,
                              s.history.column("stress_ratio"), 0));
    f.series.push_back(make_series(fines_label(s.fines_content), Series::Style::lines, strain,
                              scaled(s.history.column("volumetric_strain"), 100), 1));
  }
  return f;
}

// The legend label of the sheared fines content nearest f (a fit group's
// mean f_c is near its tests' own).
std::string nearest_label(const StudyInputs& study, double f) {
  const std::vector<double> fines = sheared_fines(study);
  if (fines.empty()) return fines_label(f);
  double best = fines.front();
  for (double x : fines)
    if (std::abs(x - f) < std::abs(best - f)) best = x;
  return fines_label(best);
}

// Fig. 12: peaks against pressure per f_c, with the Eq. 9 fits.
Figure peak_figure(const StudyInputs& study) {
  Figure f = figure("fig12_peak_stress_ratio", "Fig. 12: peak stress ratio against confining pressure",
                    "Peak stress ratio of every test (points) and the Eq. 9 fit of each fines content (lines).",
                    {panel(kPressureLabel, "peak stress ratio η_p", true)});
  const std::vector<double> pressures = sheared_pressures(study);
  for (double fines : sheared_fines(study)) {
    Series s = make_series(fines_label(fines), Series::Style::points, {}, {});
    for (const ShearRun& r : study.shears)
      if (r.fines_content == fines) {
        s.x.push_back(r.confining_pressure / kPa);
        s.y.push_back(r.peak_stress_ratio);
      }
    f.series.push_back(std::move(s));
  }
  if (study.fit && !pressures.empty()) {
    const double lo = pressures.front() / kPa, hi = pressures.back() / kPa;
    for (const Eq9Group& g : study.fit->eq9) {
      Series s = make_series("Eq. 9 fit, " + fines_label(g.fines_content), Series::Style::lines, {}, {});
      s.colour_key = nearest_label(study, g.fines_content);  // the colour of its points
      const double q[3] = {g.A1.value, g.p1_kpa.value, g.eta0.value};
      for (int i = 0; i <= 60; ++i) {
        const double sigma = hi > lo ? lo * std::pow(hi / lo, i / 60.0) : lo;
        s.x.push_back(sigma);
        s.y.push_back(fit::Eq9::stress_ratio(q, g.fines_content, sigma));
      }
      f.series.push_back(std::move(s));
    }
  }
  return f;
}

// Fig. 14 for one test: the sub-network stress ratios along it.
Figure subnetwork_curves(const StudyInputs& study, const ShearRun& s) {
  Figure f = figure("fig14_subnetworks_" + fines_stem(s.fines_content) + "_" + kpa_stem(s.confining_pressure),
                    "Fig. 14: sub-network stress ratios, " + fines_label(s.fines_content) + ", σ_c = " +
                        kpa_label(s.confining_pressure),
                    "Stress ratio carried by coarse-coarse, coarse-fine and fine-fine contacts and the walls "
                    "(axial-deviator form: the four sum to the contacts' total), with the fines-free test at the "
                    "same pressure for comparison.",
                    {panel(kAxialStrainLabel, "stress ratio q^k / p")});
  const std::vector<double> strain = scaled(s.history.column("axial_strain"), 100);
  for (const auto& [column, title] :
       {std::pair{"stress_ratio_contacts", "all contacts"}, std::pair{"stress_ratio_cc", "C-C"},
        std::pair{"stress_ratio_cf", "C-F"}, std::pair{"stress_ratio_ff", "F-F"},
        std::pair{"stress_ratio_walls", "ball-wall"}})
    f.series.push_back(make_series(title, Series::Style::lines, strain, s.history.column(column)));
  for (const ShearRun& r : study.shears)
    if (r.fines_content == 0 && r.confining_pressure == s.confining_pressure)
      f.series.push_back(make_series("all contacts, f_c = 0%", Series::Style::dashed,
                                scaled(r.history.column("axial_strain"), 100),
                                r.history.column("stress_ratio_contacts")));
  return f;
}

// Fig. 15 the paper's way (Eqs. 6-8): eta^k = q^k / p with q^k the von
// Mises form sqrt(3/2 s^k : s^k) of each ball-ball network and p the
// whole specimen's; the paper takes the three to sum to the total, so a
// network's share of the strength is eta^k over the three's sum. The
// axial-deviator form (which closes exactly with the walls) is Fig. 14's.
Figure subnetworks_at_peak(const StudyInputs& study, const Published& published,
                           const std::vector<double>& fines_list) {
  Figure f = figure("fig15_subnetworks_at_peak", "Fig. 15: sub-network stress ratios at the peak",
                    "At the peak of each test, in the paper's form (Eqs. 6-8: q^k the von Mises deviator of a "
                    "network's stress, over the specimen's p): the stress ratio of the C-C, C-F and F-F networks "
                    "(top) and each one's share of their sum (bottom), with the values Sec. 3.2 quotes.",
                    {panel(kPressureLabel, "η^k = q^k / p at the peak", true),
                     panel(kPressureLabel, "share of Σ η^k (%)", true)});
  static constexpr std::array<std::pair<const char*, const char*>, 3> kNetworks = {
      std::pair{"cc", "C-C"}, std::pair{"cf", "C-F"}, std::pair{"ff", "F-F"}};
  for (double fines : fines_list)
    for (std::size_t panel_index : {std::size_t{0}, std::size_t{1}})
      for (const auto& [name, title] : kNetworks) {
        Series s = make_series(std::string(title) + ", " + fines_label(fines), Series::Style::linespoints, {}, {},
                          panel_index);
        for (const ShearRun& r : study.shears)
          if (r.fines_content == fines && r.history.rows() > 0) {
            const SubnetworkShares at = paper_subnetwork_ratios(r);
            s.x.push_back(r.confining_pressure / kPa);
            s.y.push_back(panel_index == 0 ? at.ratio(name) : 100 * at.share(name));
          }
        f.series.push_back(std::move(s));
      }
  // The quotes are of one fines content (Sec. 3.2: 20 %).
  Series ratio = make_series("", Series::Style::points, {}, {}, 0);
  Series share = make_series("", Series::Style::points, {}, {}, 1);
  for (const Quote& q : published.quotes) {
    if (q.quantity == "stress_ratio_cf_at_peak")
      ratio.x.push_back(q.confining_pressure_kpa), ratio.y.push_back(q.value);
    if (q.quantity == "stress_ratio_cf_share_at_peak")
      share.x.push_back(q.confining_pressure_kpa), share.y.push_back(100 * q.value);
    if (q.quantity.rfind("stress_ratio_cf_", 0) == 0)
      ratio.title = share.title = "paper, C-F, " + fines_label(q.fines_content);
  }
  if (!ratio.x.empty()) f.series.push_back(std::move(ratio));
  if (!share.x.empty()) f.series.push_back(std::move(share));
  return f;
}

// Fig. 17: p1 and eta0 of the Eq. 9 fits against f_c, with the lines Eq.
// 10 implies (p1 = a_f f_c + b_f, eta0 = c_f f_c + eta_f).
Figure fit_parameters(const FitRun& fit, const Published& published) {
  Figure f = figure("fig17_eq9_parameters", "Fig. 17: Eq. 9 parameters against fines content",
                    "p1 (top) and η0 (bottom) of the Eq. 9 fit of each fines content, ±1 standard error, with the "
                    "straight lines of Eq. 10 (p1 = a_f f_c + b_f, η0 = c_f f_c + η_f): published and, when "
                    "fitted, this run's.",
                    {panel("fines content f_c (%)", "p1 (kPa)"), panel("fines content f_c (%)", "η0")});
  Series p1 = make_series("Eq. 9 fits", Series::Style::error_bars, {}, {}, 0);
  Series eta0 = make_series("Eq. 9 fits", Series::Style::error_bars, {}, {}, 1);
  for (const Eq9Group& g : fit.eq9) {
    p1.x.push_back(100 * g.fines_content), p1.y.push_back(g.p1_kpa.value), p1.y_error.push_back(g.p1_kpa.stderr_);
    eta0.x.push_back(100 * g.fines_content), eta0.y.push_back(g.eta0.value),
        eta0.y_error.push_back(g.eta0.stderr_);
  }
  f.series.push_back(std::move(p1));
  f.series.push_back(std::move(eta0));
  const auto lines = [&](const std::string& title, Series::Style style, double a_f, double b_f, double c_f,
                         double eta_f) {
    Series a = make_series(title, style, {0, 30}, {b_f, 30 * a_f / 100 + b_f}, 0);
    Series b = make_series(title, style, {0, 30}, {eta_f, 30 * c_f / 100 + eta_f}, 1);
    f.series.push_back(std::move(a));
    f.series.push_back(std::move(b));
  };
  const Eq10Published& e = published.eq10;
  lines("published Eq. 10", Series::Style::dashed, e.a_f_kpa, e.b_f_kpa, e.c_f, e.eta_f);
  if (fit.eq10)
    lines("this run's Eq. 10", Series::Style::lines, fit.eq10->a_f_kpa.value, fit.eq10->b_f_kpa.value,
          fit.eq10->c_f.value, fit.eq10->eta_f.value);
  return f;
}

// Fig. 18: the fitted Eq. 10 surface with every test's peak.
Figure eq10_surface(const StudyInputs& study, const Eq10Result& eq10) {
  Figure f = figure("fig18_eq10_surface", "Fig. 18: Eq. 10, peak stress ratio against σ_c and f_c",
                    "The fitted Eq. 10 (mesh) and every test's peak stress ratio (points).", {});
  f.three_d = true;
  Panel p = panel(kPressureLabel, "fines content f_c (%)", true);
  p.z.label = "peak stress ratio η_p";
  f.panels.push_back(p);
  const std::vector<double> pressures = sheared_pressures(study);
  const double lo = pressures.front() / kPa, hi = pressures.back() / kPa;
  double fines_hi = 0;
  for (const ShearRun& r : study.shears) fines_hi = std::max(fines_hi, r.fines_content);
  const double q[5] = {eq10.A.value, eq10.a_f_kpa.value, eq10.b_f_kpa.value, eq10.c_f.value, eq10.eta_f.value};
  Series mesh = make_series("Eq. 10 fit", Series::Style::surface, {}, {});
  constexpr int kRows = 13, kColumns = 25;
  mesh.grid_rows = kRows;
  for (int i = 0; i < kRows; ++i)
    for (int j = 0; j < kColumns; ++j) {
      const double fines = fines_hi * i / (kRows - 1);
      const double sigma = hi > lo ? lo * std::pow(hi / lo, j / double(kColumns - 1)) : lo;
      mesh.x.push_back(sigma), mesh.y.push_back(100 * fines),
          mesh.z.push_back(fit::Eq10::stress_ratio(q, fines, sigma));
    }
  f.series.push_back(std::move(mesh));
  Series points = make_series("tests", Series::Style::points, {}, {});
  for (const ShearRun& r : study.shears)
    points.x.push_back(r.confining_pressure / kPa), points.y.push_back(100 * r.fines_content),
        points.z.push_back(r.peak_stress_ratio);
  f.series.push_back(std::move(points));
  return f;
}

}  // namespace

std::string kpa_stem(double pascals) {
  char text[32];
  std::snprintf(text, sizeof text, "%gkpa", pascals / kPa);
  std::string s = text;
  std::replace(s.begin(), s.end(), '.', 'p');
  return s;
}

std::string fines_stem(double f) {
  char text[32];
  std::snprintf(text, sizeof text, "fc%g", std::round(f * 1000) / 10);
  std::string s = text;
  std::replace(s.begin(), s.end(), '.', 'p');
  return s;
}

std::string fines_label(double fines_content) {
  char text[32];
  const double percent = std::round(fines_content * 1000) / 10;  // 0.1 % resolution
  std::snprintf(text, sizeof text, "f_c = %g%%", percent);
  return text;
}

double nearest_on_log_scale(const std::vector<double>& available, double wanted) {
  double best = available.front();
  for (double a : available)
    if (std::abs(std::log(a / wanted)) < std::abs(std::log(best / wanted)) ||
        (std::abs(std::log(a / wanted)) == std::abs(std::log(best / wanted)) && a < best))
      best = a;
  return best;
}

FigurePlan study_figures(const StudyInputs& study, const Published& published, const FigureSettings& settings) {
  FigurePlan plan;
  if (study.consolidations.empty()) {
    plan.not_drawn.push_back("Figs. 5, 7, 8, 9: need triax-consolidate artifacts");
  } else {
    plan.figures.push_back(consolidation_figure(
        study, "fig05_void_ratio", "Fig. 5: void ratio during isotropic consolidation",
        "Global void ratio e against the consolidation pressure, one curve per fines content.", "void_ratio",
        "void ratio e", false));
    plan.figures.push_back(consolidation_figure(
        study, "fig07_skeleton_void_ratio", "Fig. 7: skeleton void ratio during consolidation",
        "Skeleton void ratio e* (Eq. 5: rattlers counted as voids) against the consolidation pressure.",
        "skeleton_void_ratio", "skeleton void ratio e*", false));
    plan.figures.push_back(consolidation_figure(
        study, "fig08_fines_rattlers", "Fig. 8: share of fines that are rattlers",
        "Share of the fine particles with fewer than 4 contacts, against the consolidation pressure.",
        "rattler_fraction_fines", "rattler share of fines", true));
    plan.figures.push_back(void_ratio_vs_fines(study));
  }
  if (study.micros.empty())
    plan.not_drawn.push_back("Fig. 6: needs triax-micro artifacts");
  else
    plan.figures.push_back(coordination_figure(study, settings.coordination_pressure_kpa));
  if (study.shears.empty()) {
    plan.not_drawn.push_back("Figs. 10, 12, 14, 15, 18: need triax-shear artifacts");
  } else {
    const std::vector<double> curve_pressures = chosen_curve_pressures(study, settings);
    for (double p : curve_pressures) plan.figures.push_back(stress_ratio_curves(study, p));
    plan.figures.push_back(peak_figure(study));
    const std::vector<double> fines = chosen_subnetwork_fines(study, settings);
    // Fig. 3 for one test: the largest chosen fines content (the study's
    // 20 %; f_c = 0 without fines) at the highest curve pressure.
    const double fig3_fines = fines.empty() ? sheared_fines(study).front() : fines.back();
    if (const ShearRun* s = shear_at(study, fig3_fines, curve_pressures.back()))
      plan.figures.insert(plan.figures.begin(), wall_and_contact_stress(*s));
    if (fines.empty()) plan.not_drawn.push_back("Figs. 14, 15: need shear tests with fines");
    for (double p : curve_pressures)
      for (double f : fines)
        if (const ShearRun* s = shear_at(study, f, p)) plan.figures.push_back(subnetwork_curves(study, *s));
    if (!fines.empty()) plan.figures.push_back(subnetworks_at_peak(study, published, fines));
  }
  if (!study.fit) {
    plan.not_drawn.push_back("Figs. 17, 18: need a triax-fit artifact");
  } else {
    if (study.fit->eq9.empty())
      plan.not_drawn.push_back("Fig. 17: the fit determined no Eq. 9 group");
    else
      plan.figures.push_back(fit_parameters(*study.fit, published));
    if (!study.fit->eq10)
      plan.not_drawn.push_back("Fig. 18: Eq. 10 was not fitted (" + study.fit->eq10_skipped + ")");
    else if (study.shears.empty())
      plan.not_drawn.push_back("Fig. 18: needs the triax-shear artifacts for its points");
    else
      plan.figures.push_back(eq10_surface(study, *study.fit->eq10));
  }
  // A figure with an empty panel (Fig. 8 of fines-free specimens only, say)
  // is not drawn: gnuplot has nothing to scale its axes by.
  std::vector<Figure> drawable;
  for (Figure& f : plan.figures) {
    bool empty_panel = false;
    for (std::size_t k = 0; k < f.panels.size(); ++k) empty_panel = empty_panel || f.series_in_panel(k) == 0;
    if (empty_panel)
      plan.not_drawn.push_back(f.title + ": nothing to plot in these inputs");
    else
      drawable.push_back(std::move(f));
  }
  plan.figures = std::move(drawable);
  return plan;
}

}  // namespace triax::report
