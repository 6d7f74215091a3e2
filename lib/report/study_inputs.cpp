#include "report/study_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/input_error.hpp"
#include "io/artifact_file.hpp"
#include "io/artifact_values.hpp"
#include "io/data_hash.hpp"

namespace triax::report {
namespace {

NamedTable named_table(const std::string& path, const std::string& group) {
  return {io::read_table(path, group), path + ":" + group};
}

double attribute(const std::string& path, const std::string& group, const std::string& name) {
  return io::read_double_attribute(path, group, name);
}

// Coarse and fine counts of the state in `group` (its fraction tags).
std::pair<long, long> particle_counts(const std::string& path, const std::string& group) {
  const std::vector<double> fraction = io::read_quantity(path, group + "/particles/fraction");
  const long fine = std::count(fraction.begin(), fraction.end(), 1.0);
  return {static_cast<long>(fraction.size()) - fine, fine};
}

FitParameter parameter(const std::string& path, const std::string& group, const std::string& name) {
  return {attribute(path, group, name), attribute(path, group, name + "_stderr")};
}

std::vector<std::string> numbered_groups(const std::string& path, const std::string& parent) {
  std::vector<std::string> names;
  try {
    names = io::list_groups(path, parent);
  } catch (const InputError&) {
    return {};
  }
  std::sort(names.begin(), names.end(), [](const std::string& a, const std::string& b) {
    return std::stol(a) < std::stol(b);
  });
  return names;
}

FitRun read_fit(const std::string& path, std::size_t input) {
  FitRun fit;
  fit.input = input;
  for (const std::string& k : numbered_groups(path, "/eq9")) {
    const std::string g = "/eq9/" + k;
    fit.eq9.push_back({attribute(path, g, "fines_content"), parameter(path, g, "A1"), parameter(path, g, "p1_kpa"),
                       parameter(path, g, "eta0"), attribute(path, g, "r2")});
  }
  for (const std::string& k : numbered_groups(path, "/eq9_undetermined"))
    fit.undetermined_fines.push_back(attribute(path, "/eq9_undetermined/" + k, "fines_content"));
  if (attribute(path, "/", "eq10_fitted") != 0.0) {
    Eq10Result r;
    r.A = parameter(path, "/eq10", "A");
    r.a_f_kpa = parameter(path, "/eq10", "a_f_kpa");
    r.b_f_kpa = parameter(path, "/eq10", "b_f_kpa");
    r.c_f = parameter(path, "/eq10", "c_f");
    r.eta_f = parameter(path, "/eq10", "eta_f");
    r.r2 = attribute(path, "/eq10", "r2");
    r.points = static_cast<long>(attribute(path, "/eq10", "points"));
    fit.eq10 = r;
  } else {
    fit.eq10_skipped = io::read_string_attribute(path, "/", "eq10_skipped");
  }
  return fit;
}

std::string label(const InputArtifact& a) { return "--in[" + std::to_string(a.index) + "] " + a.path; }

}  // namespace

bool NamedTable::has(const std::string& name) const {
  return std::find(table.columns.begin(), table.columns.end(), name) != table.columns.end();
}

std::vector<double> NamedTable::column(const std::string& name) const {
  const auto it = std::find(table.columns.begin(), table.columns.end(), name);
  if (it == table.columns.end()) throw InputError(origin + ": the table has no column " + name);
  const std::size_t k = static_cast<std::size_t>(it - table.columns.begin());
  std::vector<double> values;
  values.reserve(table.rows.size());
  for (const auto& row : table.rows) values.push_back(row.at(k));
  return values;
}

StudyInputs read_study_inputs(const std::vector<std::string>& paths, double fines_tolerance) {
  StudyInputs study;
  for (std::size_t k = 0; k < paths.size(); ++k) {
    const std::string& path = paths[k];
    InputArtifact a{k, path, "", "", ""};
    if (!io::has_attribute(path, "/", "program"))
      throw InputError("--in[" + std::to_string(k) + "] " + path +
                       ": no \"program\" attribute at /: not an artifact of a triax stage");
    a.program = io::read_string_attribute(path, "/", "program");
    a.program_version = io::has_attribute(path, "/", "program_version")
                            ? io::read_string_attribute(path, "/", "program_version")
                            : std::string("unknown");
    a.hash = io::data_hash(path);
    if (a.program == "triax-pack") {
      const auto [coarse, fine] = particle_counts(path, "");
      study.packs.push_back({k, attribute(path, "/", "fines_content"), attribute(path, "/", "confining_pressure"),
                             attribute(path, "/", "void_ratio"), coarse, fine});
    } else if (a.program == "triax-consolidate") {
      const std::vector<std::string> states = io::list_groups(path, "/states");
      if (states.empty()) throw InputError(label(a) + ": a consolidation without /states");
      const auto [coarse, fine] = particle_counts(path, "/states/" + states.front());
      study.consolidations.push_back(
          {k, attribute(path, "/", "fines_content"), coarse, fine, named_table(path, "/consolidation")});
    } else if (a.program == "triax-shear") {
      study.shears.push_back({k, attribute(path, "/", "fines_content"), attribute(path, "/", "confining_pressure"),
                              attribute(path, "/", "peak_stress_ratio"), attribute(path, "/", "peak_axial_strain"),
                              named_table(path, "/history")});
    } else if (a.program == "triax-micro") {
      MicroRun m{k, path, named_table(path, "/summary"), {}};
      m.groups = io::read_string_array_attribute(path, "/summary", "groups");
      if (m.groups.size() != m.summary.rows())
        throw InputError(label(a) + ": /summary has " + std::to_string(m.summary.rows()) + " rows but " +
                         std::to_string(m.groups.size()) + " groups");
      study.micros.push_back(std::move(m));
    } else if (a.program == "triax-fit") {
      if (study.fit)
        throw InputError(label(a) + ": a second fit (the first is --in[" + std::to_string(study.fit->input) +
                         "]); the report takes one");
      study.fit = read_fit(path, k);
    } else {
      throw InputError(label(a) + ": written by " + a.program +
                       "; triax-report reads the artifacts of triax-pack, triax-consolidate, triax-shear, "
                       "triax-micro and triax-fit");
    }
    study.files.push_back(std::move(a));
  }

  const auto same_fines = [&](double a, double b) { return std::abs(a - b) <= fines_tolerance; };
  std::sort(study.consolidations.begin(), study.consolidations.end(),
            [](const auto& a, const auto& b) { return a.fines_content < b.fines_content; });
  for (std::size_t i = 1; i < study.consolidations.size(); ++i)
    if (same_fines(study.consolidations[i - 1].fines_content, study.consolidations[i].fines_content))
      throw InputError(label(study.files[study.consolidations[i].input]) + ": a second consolidation at f_c = " +
                       std::to_string(study.consolidations[i].fines_content) + " (the first is --in[" +
                       std::to_string(study.consolidations[i - 1].input) +
                       "]); the report takes one per fines content (report.fines_content_tolerance)");
  std::sort(study.shears.begin(), study.shears.end(), [](const auto& a, const auto& b) {
    return a.fines_content != b.fines_content ? a.fines_content < b.fines_content
                                              : a.confining_pressure < b.confining_pressure;
  });
  for (std::size_t i = 0; i < study.shears.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_fines(study.shears[i].fines_content, study.shears[j].fines_content) &&
          study.shears[i].confining_pressure == study.shears[j].confining_pressure)
        throw InputError(label(study.files[study.shears[i].input]) + ": a second shear test at f_c = " +
                         std::to_string(study.shears[i].fines_content) + " and " +
                         std::to_string(study.shears[i].confining_pressure / 1e3) + " kPa (the first is --in[" +
                         std::to_string(study.shears[j].input) + "]); the report takes one per test");
  return study;
}

}  // namespace triax::report
