#include "report/convergence.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <tuple>

#include "core/input_error.hpp"
#include "io/artifact_file.hpp"
#include "io/artifact_values.hpp"
#include "io/data_hash.hpp"
#include "report/study_figures.hpp"
#include "report/subnetwork_shares.hpp"

namespace triax::report {
namespace {

constexpr double kSameCell = 0.10;  // relative: cells closer than this are one size
// Table 2's particle normal stiffness, k0 = 400 MPa (PHYSICS.md): a run at
// another k0 says so in its stiffness label. (The report does not link
// the engine, whose dem::Material holds the same value as its default.)
constexpr double kStudyStiffnessPerRadius = 400e6;  // N/m per m
// A test's curves figure draws the networks' panel for at most this many
// runs: three curves a run, and a legend that still reads.
constexpr std::size_t kMostRunsWithNetworks = 4;
// A test's curves figure draws every run up to this many (a legend's worth).
constexpr std::size_t kMostCurves = 12;
// The F-F curve is drawn as points, about this many along the test.
constexpr std::size_t kNetworkPoints = 60;

std::string label(std::size_t k, const std::string& path) { return "--in[" + std::to_string(k) + "] " + path; }

double attribute(const std::string& path, const std::string& name) { return io::read_double_attribute(path, "/", name); }

// The last value of a /history column.
double last_of(const NamedTable& history, const std::string& column) {
  const std::vector<double> v = history.column(column);
  if (v.empty()) throw InputError(history.origin + ": an empty history");
  return v.back();
}

ConvergenceRun read_run(const std::string& path, std::size_t k) {
  ConvergenceRun r;
  r.input = k;
  r.fines_content = attribute(path, "fines_content");
  r.confining_pressure = attribute(path, "confining_pressure");
  r.strain_rate = attribute(path, "strain_rate");
  const double target = io::has_attribute(path, "/", "inertial_number_target")
                            ? attribute(path, "inertial_number_target") : 0.0;
  r.inertial_number = target > 0 ? target : attribute(path, "max_inertial_number");
  r.fine_particles = static_cast<long>(attribute(path, "fine_count"));
  r.particles = static_cast<long>(attribute(path, "coarse_count")) + r.fine_particles;
  r.peak_stress_ratio = attribute(path, "peak_stress_ratio");
  r.peak_axial_strain = attribute(path, "peak_axial_strain");
  const NamedTable history{io::read_table(path, "/history"), path + ":/history"};
  r.initial_void_ratio = history.column("void_ratio").front();
  r.final_axial_strain = last_of(history, "axial_strain");
  r.final_stress_ratio = last_of(history, "stress_ratio");
  r.final_volumetric_strain = last_of(history, "volumetric_strain");
  r.axial_strain = history.column("axial_strain");
  r.stress_ratio = history.column("stress_ratio");
  if (history.has("stress_ratio_cc_von_mises")) {
    r.stress_ratio_cc = history.column("stress_ratio_cc_von_mises");
    r.stress_ratio_cf = history.column("stress_ratio_cf_von_mises");
    r.stress_ratio_ff = history.column("stress_ratio_ff_von_mises");
  }
  // The largest diameter, from any recorded state (radii do not change).
  const std::vector<std::string> states = io::list_groups(path, "/states");
  if (states.empty()) throw InputError(label(k, path) + ": a shear test without /states (the cell size needs one)");
  const std::string state = "/states/" + states.front();
  if (io::has_attribute(path, state, "stiffness_reading"))
    r.stiffness = io::read_string_attribute(path, state, "stiffness_reading");
  const double k0 = io::has_attribute(path, state, "stiffness_per_radius")
                        ? io::read_double_attribute(path, state, "stiffness_per_radius")
                        : kStudyStiffnessPerRadius;  // a starred attribute (state_file.hpp)
  if (k0 != kStudyStiffnessPerRadius) r.stiffness += ", k0 " + number(k0 / 1e6) + " MPa";
  const std::vector<double> radius = io::read_quantity(path, state + "/particles/radius");
  if (radius.empty()) throw InputError(label(k, path) + ": a state without particles");
  // The cell's size as the pack states it, the cube root of its volume (a
  // small cell packs a little taller than wide): the volume from the
  // solids and the void ratio at the start of the shear.
  double solids = 0.0;
  for (double r_i : radius) solids += 4.0 / 3.0 * M_PI * r_i * r_i * r_i;
  r.cell_over_d_max = std::cbrt(solids * (1.0 + r.initial_void_ratio)) /
                      (2.0 * *std::max_element(radius.begin(), radius.end()));
  return r;
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

double sample_sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0.0;
  const double m = mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

constexpr const char* kStudyStiffness = "ball_property";  // at the study's k0

std::string test_label(double fines_content, double pressure_kpa, const std::string& stiffness) {
  return fines_label(fines_content) + ", " + number(pressure_kpa) + " kPa" +
         (stiffness == kStudyStiffness ? "" : ", stiffness " + stiffness);
}

// "contact_property" -> "_contact_property", "ball_property, k0 800 MPa" ->
// "_ball_property_k0_800_mpa": a figure name's suffix ([a-z0-9_]).
std::string stiffness_stem(const std::string& stiffness) {
  if (stiffness == kStudyStiffness) return "";
  std::string stem = "_";
  for (char c : stiffness) {
    if (std::isalnum(static_cast<unsigned char>(c))) stem += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (stem.back() != '_') stem += '_';
  }
  return stem;
}

// Whether any run used another stiffness than the study's: then the tables
// say which each row used (and, without one, read as they always did).
bool stiffness_varies(const std::vector<ConvergenceRun>& runs) {
  return std::any_of(runs.begin(), runs.end(), [](const ConvergenceRun& r) { return r.stiffness != kStudyStiffness; });
}

bool same_test(const ConvergenceGroup& a, const ConvergenceGroup& b) { return a.test == b.test; }

std::vector<double> percent(std::vector<double> v) {
  for (double& x : v) x *= 100;
  return v;
}

// Every `stride`-th point of a curve, and its last.
Series thinned(Series s, std::size_t stride) {
  if (stride <= 1 || s.x.empty()) return s;
  std::vector<double> x, y;
  for (std::size_t i = 0; i < s.x.size(); i += stride) x.push_back(s.x[i]), y.push_back(s.y[i]);
  if ((s.x.size() - 1) % stride != 0) x.push_back(s.x.back()), y.push_back(s.y.back());
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

// Figs. 11 and 16 of the study: one test's runs (cells, seeds or rates)
// curve by curve, the walls' stress ratio on top and, below, the C-C, C-F
// and F-F networks' (the paper's form), one colour a run.
Figure curves_figure(const std::vector<ConvergenceRun>& runs, const std::vector<std::size_t>& members) {
  const ConvergenceRun& first = runs[members.front()];
  std::vector<std::size_t> with_networks;
  for (std::size_t k : members)
    if (runs[k].has_networks() && runs[k].fine_particles > 0) with_networks.push_back(k);
  const bool networks = !with_networks.empty() && with_networks.size() <= kMostRunsWithNetworks;
  Figure f;
  f.name = "curves_" + fines_stem(first.fines_content) + "_" + kpa_stem(first.confining_pressure) +
           stiffness_stem(first.stiffness);
  f.title = "Stress-ratio curves, " +
            test_label(first.fines_content, first.confining_pressure / 1e3, first.stiffness);
  f.caption = "The study's Figs. 11 and 16: every run of this test (its cell, inertial number and e at the start "
              "of the shear in the legend), the stress ratio q/p from the walls" +
              std::string(networks ? " (top) and the C-C (lines), C-F (dashed) and F-F (points) contact networks' "
                                     "q^k / p in the paper's form, Eqs. 6-8 (bottom)."
                                   : ".");
  const std::string strain_label = "axial strain ε_a (%)";
  f.panels = {Panel{Axis{strain_label, false, {}, {}}, Axis{"stress ratio η = q/p", false, {}, {}}, {}}};
  if (networks)
    f.panels.push_back(Panel{Axis{strain_label, false, {}, {}}, Axis{"network q^k / p (von Mises)", false, {}, {}}, {}});
  for (std::size_t k : members) {
    const ConvergenceRun& r = runs[k];
    const std::string key = "[" + std::to_string(r.input) + "]";
    const std::string title = key + " " + number(r.cell_over_d_max, 3) + " d_max, I " + number(r.inertial_number, 2) +
                              ", e " + number(r.initial_void_ratio, 3);
    const std::vector<double> strain = percent(r.axial_strain);
    f.series.push_back(make_series(title, Series::Style::lines, strain, r.stress_ratio, 0, key));
    if (!networks || std::find(with_networks.begin(), with_networks.end(), k) == with_networks.end()) continue;
    f.series.push_back(make_series(key + " C-C", Series::Style::lines, strain, r.stress_ratio_cc, 1, key));
    f.series.push_back(make_series(key + " C-F", Series::Style::dashed, strain, r.stress_ratio_cf, 1, key));
    f.series.push_back(thinned(make_series(key + " F-F", Series::Style::points, strain, r.stress_ratio_ff, 1, key),
                               std::max<std::size_t>(1, strain.size() / kNetworkPoints)));
  }
  return f;
}

}  // namespace

NetworksAtPeak networks_at_peak(const ConvergenceRun& run) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!run.has_networks()) return {nan, nan, nan};
  const std::size_t row = nearest_row(run.axial_strain, run.peak_axial_strain);
  return {run.stress_ratio_cc.at(row), run.stress_ratio_cf.at(row), run.stress_ratio_ff.at(row)};
}

std::vector<ConvergenceRun> read_convergence_runs(const std::vector<std::string>& paths,
                                                  std::vector<InputArtifact>& files) {
  std::vector<ConvergenceRun> runs;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string& path = paths[k];
    if (!io::has_attribute(path, "/", "program"))
      throw InputError(label(k, path) + ": no \"program\" attribute at /: not an artifact of a triax stage");
    InputArtifact a{k, path, io::read_string_attribute(path, "/", "program"), "unknown", io::data_hash(path)};
    if (io::has_attribute(path, "/", "program_version"))
      a.program_version = io::read_string_attribute(path, "/", "program_version");
    if (a.program != "triax-shear")
      throw InputError(label(k, path) + ": written by " + a.program +
                       "; the convergence report (report.layout: convergence) reads triax-shear artifacts only");
    runs.push_back(read_run(path, k));
    files.push_back(std::move(a));
  }
  return runs;
}

std::vector<ConvergenceGroup> group_convergence_runs(const std::vector<ConvergenceRun>& runs, double fines_tolerance) {
  // Fines contents and cells cluster (seeds differ a little); pressures and
  // inertial numbers are what the pipeline set, so equal means equal.
  std::vector<std::size_t> order(runs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(runs[a].fines_content, runs[a].confining_pressure, runs[a].stiffness,
                    runs[a].cell_over_d_max, runs[a].input) <
           std::tie(runs[b].fines_content, runs[b].confining_pressure, runs[b].stiffness,
                    runs[b].cell_over_d_max, runs[b].input);
  });
  std::vector<ConvergenceGroup> groups;
  std::vector<double> group_fines, group_cell_first;  // the first run's, for clustering
  for (std::size_t k : order) {
    const ConvergenceRun& r = runs[k];
    ConvergenceGroup* g = nullptr;
    for (std::size_t i = 0; i < groups.size() && !g; ++i)
      if (std::abs(group_fines[i] - r.fines_content) <= fines_tolerance &&
          groups[i].pressure_kpa == r.confining_pressure / 1e3 &&
          groups[i].stiffness == r.stiffness &&
          std::abs(groups[i].inertial_number - r.inertial_number) <= 1e-9 * r.inertial_number &&
          std::abs(r.cell_over_d_max - group_cell_first[i]) <= kSameCell * group_cell_first[i])
        g = &groups[i];
    if (!g) {
      std::size_t test = groups.size();  // a new test unless one at this f_c, pressure and reading exists
      for (std::size_t i = 0; i < groups.size(); ++i)
        if (std::abs(group_fines[i] - r.fines_content) <= fines_tolerance &&
            groups[i].pressure_kpa == r.confining_pressure / 1e3 && groups[i].stiffness == r.stiffness)
          test = groups[i].test;
      groups.emplace_back();
      g = &groups.back();
      g->test = test;
      g->fines_content = r.fines_content;
      g->pressure_kpa = r.confining_pressure / 1e3;
      g->inertial_number = r.inertial_number;
      g->stiffness = r.stiffness;
      group_fines.push_back(r.fines_content);
      group_cell_first.push_back(r.cell_over_d_max);
    }
    g->runs.push_back(k);
  }
  for (ConvergenceGroup& g : groups) {
    std::vector<double> peak, cell, n, e0, strain, eta_end, epsv_end, fines;
    for (std::size_t k : g.runs) {
      const ConvergenceRun& r = runs[k];
      peak.push_back(r.peak_stress_ratio);
      cell.push_back(r.cell_over_d_max);
      n.push_back(static_cast<double>(r.particles));
      e0.push_back(r.initial_void_ratio);
      strain.push_back(r.peak_axial_strain);
      eta_end.push_back(r.final_stress_ratio);
      epsv_end.push_back(r.final_volumetric_strain);
      fines.push_back(r.fines_content);
    }
    g.fines_content = mean(fines);
    g.cell_over_d_max = mean(cell);
    g.particles = mean(n);
    g.initial_void_ratio = mean(e0);
    g.peak_mean = mean(peak);
    g.peak_sd = sample_sd(peak);
    g.peak_strain_mean = mean(strain);
    g.final_stress_ratio_mean = mean(eta_end);
    g.final_volumetric_strain_mean = mean(epsv_end);
  }
  // Test ids follow the first run's fines content and pressure.
  std::sort(groups.begin(), groups.end(), [](const ConvergenceGroup& a, const ConvergenceGroup& b) {
    return std::make_tuple(a.test, a.cell_over_d_max, -a.inertial_number) <
           std::make_tuple(b.test, b.cell_over_d_max, -b.inertial_number);
  });
  for (ConvergenceGroup& g : groups) {
    const ConvergenceGroup* slowest = &g;
    const ConvergenceGroup* largest = &g;
    for (const ConvergenceGroup& o : groups) {
      if (!same_test(o, g)) continue;
      const bool same_cell = std::abs(o.cell_over_d_max - g.cell_over_d_max) <= kSameCell * g.cell_over_d_max;
      if (same_cell && o.inertial_number < slowest->inertial_number) slowest = &o;
      if (o.inertial_number == g.inertial_number && o.cell_over_d_max > largest->cell_over_d_max) largest = &o;
    }
    g.peak_minus_slowest = g.peak_mean - slowest->peak_mean;
    g.peak_minus_largest = g.peak_mean - largest->peak_mean;
  }
  return groups;
}

ConvergencePlan convergence_plan(const std::vector<ConvergenceRun>& runs, const std::vector<ConvergenceGroup>& groups,
                                 const std::vector<InputArtifact>& files) {
  ConvergencePlan plan;

  TextTable summary;
  summary.title = "Peak stress ratio by fines content, pressure, cell and inertial number";
  summary.columns = {"f_c", "σ_c (kPa)", "cell / d_max", "particles", "I", "tests", "e at shear start",
                     "peak η (mean)", "sd", "ε_a at peak (%)", "η at end", "ε_v at end (%)",
                     "peak − slowest I", "peak − largest cell"};
  for (const ConvergenceGroup& g : groups)
    summary.rows.push_back({number(100 * g.fines_content, 3) + "%", number(g.pressure_kpa), number(g.cell_over_d_max, 3),
                            number(g.particles, 5), number(g.inertial_number, 2), std::to_string(g.runs.size()),
                            number(g.initial_void_ratio), number(g.peak_mean),
                            g.runs.size() > 1 ? number(g.peak_sd, 2) : std::string(kNone),
                            number(100 * g.peak_strain_mean, 3), number(g.final_stress_ratio_mean),
                            number(100 * g.final_volumetric_strain_mean, 3), signed_number(g.peak_minus_slowest),
                            signed_number(g.peak_minus_largest)});
  const bool varied = stiffness_varies(runs);
  if (varied) {  // beside the pressure
    summary.columns.insert(summary.columns.begin() + 2, "stiffness");
    for (std::size_t k = 0; k < groups.size(); ++k)
      summary.rows[k].insert(summary.rows[k].begin() + 2, groups[k].stiffness);
  }
  summary.note = "Groups: tests at one f_c, σ_c and I on cells within 10 % of each other (their seeds); sd is the "
                 "sample standard deviation of their peaks. Contraction is ε_v > 0. The last two columns are the "
                 "mean peak minus that of the same test at the smallest I on the same cell, and at the largest "
                 "cell at the same I.";
  plan.tables.push_back(summary);

  TextTable each;
  each.title = "Every test";
  each.columns = {"input", "f_c", "σ_c (kPa)", "cell / d_max", "particles", "I", "rate (1/s)", "peak η",
                  "ε_a at peak (%)", "ε_a at end (%)"};
  std::vector<std::size_t> order(runs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_tuple(runs[a].fines_content, runs[a].confining_pressure, runs[a].stiffness,
                           runs[a].cell_over_d_max, -runs[a].inertial_number) <
           std::make_tuple(runs[b].fines_content, runs[b].confining_pressure, runs[b].stiffness,
                           runs[b].cell_over_d_max, -runs[b].inertial_number);
  });
  for (std::size_t k : order) {
    const ConvergenceRun& r = runs[k];
    each.rows.push_back({"[" + std::to_string(r.input) + "]", number(100 * r.fines_content, 4) + "%",
                         number(r.confining_pressure / 1e3), number(r.cell_over_d_max, 4), std::to_string(r.particles),
                         number(r.inertial_number, 2), number(r.strain_rate, 4), number(r.peak_stress_ratio),
                         number(100 * r.peak_axial_strain, 3), number(100 * r.final_axial_strain, 3)});
    if (varied) each.rows.back().insert(each.rows.back().begin() + 3, r.stiffness);
  }
  if (varied) each.columns.insert(each.columns.begin() + 3, "stiffness");
  plan.tables.push_back(each);

  TextTable networks;
  networks.title = "Contact networks at the peak";
  networks.columns = {"input", "f_c", "σ_c (kPa)", "cell / d_max", "I", "peak η", "η^CC", "η^CF", "η^FF",
                      "C-C share", "C-F share", "F-F share"};
  for (std::size_t k : order) {
    const ConvergenceRun& r = runs[k];
    if (!r.has_networks() || r.fine_particles == 0) continue;
    const NetworksAtPeak at = networks_at_peak(r);
    const SubnetworkShares shares{at.cc, at.cf, at.ff};
    networks.rows.push_back({"[" + std::to_string(r.input) + "]", number(100 * r.fines_content, 4) + "%",
                             number(r.confining_pressure / 1e3), number(r.cell_over_d_max, 4),
                             number(r.inertial_number, 2), number(r.peak_stress_ratio), number(at.cc), number(at.cf),
                             number(at.ff), number(100 * shares.share("cc"), 3) + "%",
                             number(100 * shares.share("cf"), 3) + "%", number(100 * shares.share("ff"), 3) + "%"});
  }
  networks.note = "The paper's form (Eqs. 6-8): η^k = q^k / p, q^k the von Mises deviator of the stress carried by "
                  "the network's contacts and p the specimen's; a share is η^k over the three's sum. The study's "
                  "Figs. 14-16 find C-C carrying the most and F-F the least. Tests without fines are left out.";
  if (!networks.rows.empty()) plan.tables.push_back(networks);

  TextTable inputs;
  inputs.title = "Inputs";
  inputs.columns = {"k", "file", "program", "version", "hash"};
  for (const InputArtifact& a : files)
    inputs.rows.push_back({std::to_string(a.index), a.path, a.program, a.program_version, a.hash});
  plan.tables.push_back(inputs);

  // A figure per varied quantity, drawn when some test has two values of it.
  // by_cell: one specimen (test and cell) at several I; by_rate: one test
  // and I on several cells (in the groups' order: by cell).
  std::vector<std::vector<const ConvergenceGroup*>> by_cell;
  std::map<std::pair<std::size_t, double>, std::vector<const ConvergenceGroup*>> by_rate;
  for (const ConvergenceGroup& g : groups) {
    auto bucket = std::find_if(by_cell.begin(), by_cell.end(), [&](const auto& list) {
      const ConvergenceGroup& o = *list.front();
      return same_test(o, g) && std::abs(o.cell_over_d_max - g.cell_over_d_max) <= kSameCell * o.cell_over_d_max;
    });
    if (bucket == by_cell.end()) by_cell.push_back({&g});
    else bucket->push_back(&g);
    by_rate[{g.test, g.inertial_number}].push_back(&g);
  }

  Figure rate;
  rate.name = "convergence_rate";
  rate.title = "Peak stress ratio against the inertial number";
  rate.caption = "Each line is one specimen (f_c, σ_c, cell) sheared at several inertial numbers I = rate d / "
                 "sqrt(σ_c / ρ): where the line turns flat, the peak no longer depends on the rate. The lower "
                 "panel is the volumetric strain at the end of the test (contraction > 0).";
  rate.panels = {Panel{Axis{"inertial number I", true, {}, {}}, Axis{"peak stress ratio", false, {}, {}}, {}},
                 Panel{Axis{"inertial number I", true, {}, {}}, Axis{"ε_v at the end (%)", false, {}, {}}, {}}};
  for (const std::vector<const ConvergenceGroup*>& list : by_cell) {
    if (list.size() < 2) continue;
    std::vector<const ConvergenceGroup*> sorted = list;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto* a, const auto* b) { return a->inertial_number < b->inertial_number; });
    const std::string title = test_label(sorted.front()->fines_content, sorted.front()->pressure_kpa,
                                         sorted.front()->stiffness) + ", " +
                              number(sorted.front()->cell_over_d_max, 3) + " d_max";
    Series peak{title, Series::Style::linespoints, {}, {}, {}, {}, 0, 0, ""};
    Series dilation{title, Series::Style::linespoints, {}, {}, {}, {}, 0, 1, ""};
    for (const ConvergenceGroup* g : sorted) {
      peak.x.push_back(g->inertial_number);
      peak.y.push_back(g->peak_mean);
      dilation.x.push_back(g->inertial_number);
      dilation.y.push_back(100 * g->final_volumetric_strain_mean);
    }
    rate.series.push_back(std::move(peak));
    rate.series.push_back(std::move(dilation));
  }
  if (rate.series.empty())
    plan.not_drawn.push_back("convergence_rate: no specimen was sheared at two inertial numbers");
  else
    plan.figures.push_back(std::move(rate));

  Figure size;
  size.name = "convergence_size";
  size.title = "Peak stress ratio against the cell size";
  size.caption = "Mean peak stress ratio of the seeds at each cell size (cube root of the cell volume at the start "
                 "of the shear over the largest diameter), with ±1 sample standard deviation; one inertial number per line.";
  size.panels = {Panel{Axis{"cell size / d_max", false, {}, {}}, Axis{"peak stress ratio", false, {}, {}}, {}}};
  for (const auto& [key, list] : by_rate) {
    if (list.size() < 2) continue;
    const std::string title =
        test_label(list.front()->fines_content, list.front()->pressure_kpa, list.front()->stiffness) +
        ", I = " + number(key.second, 2);
    Series s{title, Series::Style::error_bars, {}, {}, {}, {}, 0, 0, ""};
    for (const ConvergenceGroup* g : list) {  // groups are sorted by cell within a test
      s.x.push_back(g->cell_over_d_max);
      s.y.push_back(g->peak_mean);
      s.y_error.push_back(g->peak_sd);
    }
    size.series.push_back(std::move(s));
  }
  // A d_max of room either side, so that the end points' error bars are
  // not drawn on the frame.
  double smallest = INFINITY, largest = 0.0;
  for (const Series& s : size.series)
    for (double x : s.x) smallest = std::min(smallest, x), largest = std::max(largest, x);
  if (!size.series.empty()) size.panels[0].x.min = smallest - 1.0, size.panels[0].x.max = largest + 1.0;
  if (size.series.empty())
    plan.not_drawn.push_back("convergence_size: no test was run on two cell sizes at one inertial number");
  else
    plan.figures.push_back(std::move(size));

  // One curves figure per test run more than once, in the groups' order;
  // a test of more runs than a legend holds shows one seed per group.
  std::vector<std::vector<std::size_t>> tests, firsts;  // run indices, by test id
  for (const ConvergenceGroup& g : groups) {
    if (g.test >= tests.size()) tests.resize(g.test + 1), firsts.resize(g.test + 1);
    tests[g.test].insert(tests[g.test].end(), g.runs.begin(), g.runs.end());
    firsts[g.test].push_back(g.runs.front());
  }
  bool any_curves = false;
  for (std::size_t t = 0; t < tests.size(); ++t) {
    if (tests[t].size() < 2) continue;
    const bool all = tests[t].size() <= kMostCurves;
    Figure f = curves_figure(runs, all ? tests[t] : firsts[t]);
    if (!all)
      f.caption += " One seed of each cell and inertial number (" + std::to_string(firsts[t].size()) + " of " +
                   std::to_string(tests[t].size()) + " runs).";
    plan.figures.push_back(std::move(f));
    any_curves = true;
  }
  if (!any_curves) plan.not_drawn.push_back("curves_*: no test was run more than once");
  return plan;
}

}  // namespace triax::report
