#include "stage/micro_stage.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "analysis/contact_forces.hpp"
#include "analysis/state_analysis.hpp"
#include "core/input_error.hpp"
#include "io/state_file.hpp"
#include "io/text_file.hpp"
#include "io/xdmf.hpp"
#include "stage/program.hpp"
#include "stage/stage_run.hpp"

namespace triax::stage {
namespace {

constexpr const char* kProgram = "triax-micro";
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// A state an input file holds.
struct SourceState {
  std::size_t input = 0;   // position on the command line
  std::string group;       // in the input: "/" or "/states/<name>"
  std::string name;        // "root" or <name>
  double confining_pressure = 0.0;  // Pa
  double axial_strain = nan;        // shear states only
  bool peak = false;
};

// Every state of the file: the /states/* groups that hold one, or else the
// state at "/" (read_state refuses a file that holds none, by name).
std::vector<SourceState> states_of(const std::string& path, std::size_t input) {
  std::vector<SourceState> out;
  std::vector<std::string> names;
  try {
    names = io::list_groups(path, "/states");
  } catch (const InputError&) {
    // No /states: a single state at the root, checked below.
  }
  for (const std::string& name : names) {
    const std::string group = "/states/" + name;
    if (!io::has_attribute(path, group, "stage")) continue;
    SourceState s{input, group, name, io::read_state_label(path, group).confining_pressure, nan, name == "peak"};
    if (io::has_attribute(path, group, "axial_strain"))
      s.axial_strain = io::read_double_attribute(path, group, "axial_strain");
    out.push_back(s);
  }
  if (out.empty()) {
    (void)io::read_state(path, "/");  // "FILE: /particles/radius is missing: not a specimen state"
    out.push_back({input, "/", "root", io::read_state_label(path, "/").confining_pressure, nan, false});
  }
  // By pressure, then strain (a shear's peak falls among its strains).
  std::stable_sort(out.begin(), out.end(), [](const SourceState& a, const SourceState& b) {
    const double ea = std::isnan(a.axial_strain) ? -1.0 : a.axial_strain;
    const double eb = std::isnan(b.axial_strain) ? -1.0 : b.axial_strain;
    return a.confining_pressure != b.confining_pressure ? a.confining_pressure < b.confining_pressure : ea < eb;
  });
  return out;
}

const analysis::Subnetwork kNetworks[] = {analysis::Subnetwork::coarse_coarse, analysis::Subnetwork::coarse_fine,
                                          analysis::Subnetwork::fine_fine, analysis::Subnetwork::walls};

// The /summary columns and one state's row (micro_stage.hpp lists them).
std::vector<std::string> summary_columns() {
  std::vector<std::string> c = {"input", "confining_pressure", "axial_strain", "is_peak", "particles",
                                "coarse_count", "fine_count", "fines_content", "void_ratio",
                                "skeleton_void_ratio", "mean_coordination", "mechanical_coordination",
                                "rattler_fraction", "rattler_fraction_coarse", "rattler_fraction_fines", "p", "q",
                                "stress_ratio", "p_contacts", "q_contacts", "stress_ratio_contacts",
                                "p_ball_ball", "stress_ratio_ball_ball"};
  for (const auto k : kNetworks) c.push_back(std::string("stress_ratio_") + analysis::subnetwork_name(k));
  for (const auto k : kNetworks) c.push_back(std::string("stress_ratio_") + analysis::subnetwork_name(k) + "_von_mises");
  for (const auto k : kNetworks) c.push_back(std::string("contacts_") + analysis::subnetwork_name(k));
  return c;
}

std::vector<std::string> summary_units(const std::vector<std::string>& columns) {
  std::vector<std::string> units;
  for (const std::string& c : columns)
    units.push_back(c == "confining_pressure" || c == "p" || c == "q" || c.rfind("p_", 0) == 0 ||
                            c.rfind("q_", 0) == 0
                        ? "Pa"
                        : "1");
  return units;
}

std::vector<double> summary_row(const SourceState& s, const analysis::StateAnalysis& a) {
  const analysis::SkeletonSummary& k = a.skeleton;
  std::vector<double> r = {static_cast<double>(s.input),
                           s.confining_pressure,
                           s.axial_strain,
                           s.peak ? 1.0 : 0.0,
                           static_cast<double>(a.coordination.size()),
                           static_cast<double>(a.census.coarse),
                           static_cast<double>(a.census.fine),
                           a.census.fines_content,
                           k.void_ratio,
                           k.skeleton_void_ratio,
                           k.mean_coordination,
                           k.mechanical_coordination,
                           k.rattler_fraction,
                           k.rattler_fraction_coarse,
                           k.rattler_fraction_fines,
                           a.walls.p,
                           a.walls.q,
                           a.walls.stress_ratio,
                           a.contacts.p,
                           a.contacts.q,
                           a.contacts.stress_ratio,
                           a.ball_ball.p,
                           a.ball_ball.stress_ratio};
  for (const auto n : kNetworks) r.push_back(a.ratios[static_cast<int>(n)].axial);
  for (const auto n : kNetworks) r.push_back(a.ratios[static_cast<int>(n)].von_mises);
  for (const auto n : kNetworks) r.push_back(static_cast<double>(a.subnetworks.contacts[static_cast<int>(n)]));
  return r;
}

std::vector<double> flat(const dem::Mat3& m) {
  std::vector<double> v(9);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v[static_cast<std::size_t>(3 * i + j)] = m(i, j);
  return v;
}

// One analysed state's group (micro_stage.hpp).
void write_analysis(io::ArtifactWriter& w, const std::string& g, const SourceState& s, const dem::System& system,
                    const analysis::StateAnalysis& a, const std::vector<std::string>& columns,
                    const std::vector<double>& row) {
  const dem::ParticleSet& ps = system.particles();
  const std::uint64_t n = ps.size();
  std::vector<double> position(3 * n);
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 3; ++c) position[3 * p + static_cast<std::size_t>(c)] = ps.position[p][c];
  std::vector<std::uint8_t> fraction(n);
  for (std::size_t p = 0; p < n; ++p) fraction[p] = static_cast<std::uint8_t>(ps.fraction[p]);
  w.write_doubles(g + "/particles/position", {n, 3}, position, "m");
  w.write_doubles(g + "/particles/radius", {n}, ps.radius, "m");
  w.write_uint8s(g + "/particles/fraction", {n}, fraction, "1");
  w.write_int64s(g + "/particles/id", {n}, ps.id, "1");
  w.write_int32s(g + "/particles/coordination", {n}, a.coordination, "1");
  w.write_uint8s(g + "/particles/rattler", {n}, a.rattler, "1");

  std::vector<std::vector<double>> histogram;
  for (std::size_t z = 0; z < a.histogram.size(); ++z) {
    const auto coarse = static_cast<double>(a.histogram.coarse[z]), fine = static_cast<double>(a.histogram.fine[z]);
    histogram.push_back({static_cast<double>(z), coarse, fine, coarse + fine});
  }
  w.write_table(g + "/coordination_histogram", {"coordination", "coarse", "fine", "all"}, histogram,
                {"1", "1", "1", "1"});

  w.write_doubles(g + "/stress/total", {3, 3}, flat(a.contact_stress.total), "Pa");
  w.write_doubles(g + "/stress/ball_ball", {3, 3}, flat(a.contact_stress.ball_ball), "Pa");
  w.write_doubles(g + "/stress/ball_wall", {3, 3}, flat(a.contact_stress.ball_wall), "Pa");
  for (const auto k : kNetworks) {
    const std::string sub = g + "/subnetworks/" + analysis::subnetwork_name(k);
    const int i = static_cast<int>(k);
    w.write_doubles(sub + "/stress", {3, 3}, flat(a.subnetworks.stress[static_cast<std::size_t>(i)]), "Pa");
    w.set_attribute(sub, "stress_ratio", a.ratios[static_cast<std::size_t>(i)].axial);
    w.set_attribute(sub, "stress_ratio_von_mises", a.ratios[static_cast<std::size_t>(i)].von_mises);
    w.set_attribute(sub, "contacts", a.subnetworks.contacts[static_cast<std::size_t>(i)]);
  }
  for (std::size_t c = 0; c < columns.size(); ++c) w.set_attribute(g, columns[c], row[c]);
  w.set_attribute(g, "source_group", s.group);
}

// The force chains of one state (micro_stage.hpp: contacts/*).
void write_contact_forces(io::ArtifactWriter& w, const std::string& g, const analysis::ContactForces& c) {
  const std::uint64_t m = c.size();
  w.write_int32s(g + "/contacts/pairs", {m, 2}, c.pairs, "1");
  w.write_doubles(g + "/contacts/normal_force", {m}, c.normal_force, "N");
  w.write_doubles(g + "/contacts/force", {m, 3}, c.force, "N");
  w.write_uint8s(g + "/contacts/kind", {m}, c.kind, "1");
  // The codes' names, so that h5py users need not look them up.
  w.set_attribute(g + "/contacts/kind", "kinds", std::vector<std::string>{"cc", "cf", "ff"});
}

// A state's particles (point cloud) and its force chains (line segments).
std::vector<io::XdmfGrid> xdmf_grids(const std::string& name, const std::string& group, std::uint64_t n,
                                     std::uint64_t contacts) {
  using N = io::XdmfNumber;
  return {{name,
           group,
           n,
           std::nullopt,
           {{"radius", "particles/radius", N::float64, 1},
            {"fraction", "particles/fraction", N::uint8, 1},
            {"id", "particles/id", N::int64, 1},
            {"coordination", "particles/coordination", N::int32, 1},
            {"rattler", "particles/rattler", N::uint8, 1}}},
          {name + " force chains",
           group,
           n,
           io::XdmfSegments{"contacts/pairs", N::int32, contacts},
           {{"normal_force", "contacts/normal_force", N::float64, 1},
            {"force", "contacts/force", N::float64, 3},
            {"kind", "contacts/kind", N::uint8, 1}}}};
}

// micro.* keys.
analysis::RattlerRule read_rattler_rule(io::Config& config) {
  analysis::RattlerRule rule;
  rule.min_contacts = static_cast<int>(config.get_int("micro.rattler_min_contacts", 4, io::Range{0, 64, true, true}));
  rule.iterative = config.get_bool("micro.rattler_iterative", false);
  return rule;
}

// What the states' analyses add up to beside their groups: the /summary
// rows, the CSV tables and the ParaView grids.
struct MicroTables {
  std::vector<std::string> columns = summary_columns();
  std::vector<std::vector<double>> rows;
  std::vector<std::string> groups;
  io::CsvTable summary_csv, coordination_csv;
  std::vector<io::XdmfGrid> grids;

  MicroTables() {
    summary_csv.columns = {"group"};
    summary_csv.columns.insert(summary_csv.columns.end(), columns.begin(), columns.end());
    coordination_csv.columns = {"group", "coordination", "coarse", "fine", "all", "share_coarse", "share_fine",
                                "share_all"};
  }

  void add(const std::string& name, const std::string& group, const std::vector<double>& row,
           const analysis::StateAnalysis& a, std::uint64_t particles, std::uint64_t contacts) {
    rows.push_back(row);
    groups.push_back(group);
    std::vector<std::string> cells = {group};
    for (const double v : row) cells.push_back(io::csv_number(v));
    summary_csv.add_row(cells);
    const auto share = [](std::int64_t count, std::int64_t of) {
      return io::csv_number(of > 0 ? static_cast<double>(count) / static_cast<double>(of) : 0.0);
    };
    const std::int64_t all = a.census.coarse + a.census.fine;
    for (std::size_t z = 0; z < a.histogram.size(); ++z) {
      const std::int64_t c = a.histogram.coarse[z], f = a.histogram.fine[z];
      coordination_csv.add_row({group, std::to_string(z), std::to_string(c), std::to_string(f), std::to_string(c + f),
                                share(c, a.census.coarse), share(f, a.census.fine), share(c + f, all)});
    }
    for (io::XdmfGrid& g : xdmf_grids(name, group, particles, contacts)) grids.push_back(std::move(g));
  }

  double at(std::size_t r, const char* column) const {
    return rows[r][static_cast<std::size_t>(std::find(columns.begin(), columns.end(), column) - columns.begin())];
  }
};

// Analyse one state, write its group and add it to the tables; returns
// what the progress line says of it.
std::string analyse_into(io::ArtifactWriter& writer, MicroTables& tables, const std::string& input, std::size_t k,
                         const SourceState& s, const analysis::RattlerRule& rule) {
  const dem::System system(io::read_state(input, s.group));
  const analysis::StateAnalysis a = analysis::analyse_state(system, rule);
  const std::string name = std::to_string(k) + "/" + s.name;
  const std::string group = "/states/" + name;
  const std::vector<double> row = summary_row(s, a);
  write_analysis(writer, group, s, system, a, tables.columns, row);
  const analysis::ContactForces forces = analysis::contact_forces(system);
  write_contact_forces(writer, group, forces);
  tables.add(name, group, row, a, system.particles().size(), forces.size());
  char text[512];
  std::snprintf(text, sizeof text, "%s %s: %zu particles, e = %.4f, e* = %.4f, CN = %.3f, eta = %.4f", input.c_str(),
                s.group.c_str(), system.particles().size(), a.skeleton.void_ratio, a.skeleton.skeleton_void_ratio,
                a.skeleton.mean_coordination, a.contacts.stress_ratio);
  return text;
}

// The file-level datasets and attributes, the CSV tables and the XDMF
// beside OUT, then OUT itself.
void finish_micro_artifact(io::ArtifactWriter& writer, const MicroTables& tables, const analysis::RattlerRule& rule,
                           const std::string& out) {
  writer.write_table("/summary", tables.columns, tables.rows, summary_units(tables.columns));
  writer.set_attribute("/summary", "groups", tables.groups);
  writer.set_attribute("/", "stage", "micro");
  writer.set_attribute("/", "rattler_min_contacts", rule.min_contacts);
  writer.set_attribute("/", "rattler_iterative", static_cast<std::int64_t>(rule.iterative ? 1 : 0));
  // The tables first: a reader that finds OUT finds everything beside it.
  io::write_text_atomically(io::sibling_path(out, ".summary.csv"), tables.summary_csv.text());
  io::write_text_atomically(io::sibling_path(out, ".coordination.csv"), tables.coordination_csv.text());
  io::write_xdmf_beside(out, tables.grids);
  writer.commit();
}

void print_micro_summary(const MicroTables& tables, const std::string& out, std::size_t inputs) {
  std::printf("%s: wrote %s: %zu states of %zu inputs\n", kProgram, out.c_str(), tables.rows.size(), inputs);
  std::printf("%-28s %10s %8s %8s %8s %9s %8s\n", "state", "sigma_kPa", "e", "e*", "CN", "rattl_f", "eta");
  for (std::size_t r = 0; r < tables.rows.size(); ++r)
    std::printf("%-28s %10.4g %8.4f %8.4f %8.3f %9.3f %8.4f\n", tables.groups[r].c_str(),
                tables.at(r, "confining_pressure") / 1e3, tables.at(r, "void_ratio"),
                tables.at(r, "skeleton_void_ratio"), tables.at(r, "mean_coordination"),
                tables.at(r, "rattler_fraction_fines"), tables.at(r, "stress_ratio_contacts"));
}

}  // namespace

int run_micro_stage(const StageOptions& options) {
  (void)use_threads(options.threads);  // the analysis is serial; validated like every stage's
  io::Config config = load_config(options.config_path, options.sets);
  if (options.inputs.empty()) throw InputError("--in: triax-micro needs at least one state, consolidation or shear artifact");
  check_output_path(options.out, "the micro-analysis artifact", options.inputs);
  const analysis::RattlerRule rule = read_rattler_rule(config);
  config.require_all_used(other_sections({"micro"}, /*reads_engine=*/false));

  std::vector<std::vector<SourceState>> sources;
  std::size_t total = 0;
  for (std::size_t k = 0; k < options.inputs.size(); ++k) {
    sources.push_back(states_of(options.inputs[k], k));
    total += sources.back().size();
  }

  io::ArtifactWriter writer(options.out, make_provenance(kProgram, config, options.inputs));
  MicroTables tables;
  const auto started = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < sources.size(); ++k)
    for (const SourceState& s : sources[k]) {
      const std::string line = analyse_into(writer, tables, options.inputs[k], k, s, rule);
      if (options.quiet) continue;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      std::fprintf(stderr, "%s: [%zu/%zu] %s (%.1f s)\n", kProgram, tables.rows.size(), total, line.c_str(), seconds);
    }
  finish_micro_artifact(writer, tables, rule, options.out);
  print_micro_summary(tables, options.out, options.inputs.size());
  return 0;
}

}  // namespace triax::stage
