#pragma once
// What triax-report reads: the study's artifacts, each recognised by the
// program that wrote it (its "program" attribute), and kept with its
// provenance so that every number in the report can name where it came
// from. Only the tables and attributes the figures need are read; states
// stay in their files (the micro artifacts' coordination histograms are
// read on demand).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/table.hpp"

namespace triax::report {

// One --in file.
struct InputArtifact {
  std::size_t index = 0;        // position on the command line: "[k]" in the report
  std::string path;
  std::string program;          // triax-pack, triax-consolidate, ...
  std::string program_version;  // git describe of the build that wrote it
  std::string hash;             // XXH3-64 of its bytes (hex), as the provenance has it
};

// A numeric table (core::Table) with columns looked up by name.
struct NamedTable {
  core::Table table;
  std::string origin;  // "FILE:/group", for errors
  // The column, every row; InputError naming origin and column if absent.
  std::vector<double> column(const std::string& name) const;
  bool has(const std::string& name) const;
  std::size_t rows() const { return table.rows.size(); }
};

struct PackRun {
  std::size_t input = 0;
  double fines_content = 0;        // measured mass fraction
  double confining_pressure = 0;   // Pa
  double void_ratio = 0;
  long coarse = 0, fine = 0;
};

struct ConsolidationRun {
  std::size_t input = 0;
  double fines_content = 0;
  long coarse = 0, fine = 0;  // particle counts (of its first state)
  NamedTable path;            // /consolidation: pressure (Pa), void_ratio, ...
};

struct ShearRun {
  std::size_t input = 0;
  double fines_content = 0;
  double confining_pressure = 0;  // Pa
  double peak_stress_ratio = 0, peak_axial_strain = 0;
  NamedTable history;             // /history
};

struct MicroRun {
  std::size_t input = 0;
  std::string path;
  NamedTable summary;               // /summary, one row per analysed state
  std::vector<std::string> groups;  // the states' groups, in /summary's order
};

// The fit's numbers (fit.h5: lib/fit/fit_artifact.hpp).
struct FitParameter {
  double value = 0, stderr_ = 0;
};
struct Eq9Group {
  double fines_content = 0;
  FitParameter A1, p1_kpa, eta0;
  double r2 = 0;
};
struct Eq10Result {
  FitParameter A, a_f_kpa, b_f_kpa, c_f, eta_f;
  double r2 = 0;
  long points = 0;
};
struct FitRun {
  std::size_t input = 0;
  std::vector<Eq9Group> eq9;  // ascending f_c, determined groups only
  std::vector<double> undetermined_fines;  // groups the fit could not determine
  std::optional<Eq10Result> eq10;
  std::string eq10_skipped;   // why not, when no eq10
};

struct StudyInputs {
  std::vector<InputArtifact> files;
  std::vector<PackRun> packs;
  std::vector<ConsolidationRun> consolidations;  // ascending f_c
  std::vector<ShearRun> shears;                  // ascending f_c, then pressure
  std::vector<MicroRun> micros;
  std::optional<FitRun> fit;
};

// Reads every input. InputError naming the file when one is not a triax
// artifact, is of a program the report does not read, lacks what the
// report needs, or repeats a test (two shears at one f_c and pressure, two
// consolidations at one f_c, two fits): fines contents closer than
// `fines_tolerance` count as one.
StudyInputs read_study_inputs(const std::vector<std::string>& paths, double fines_tolerance);

}  // namespace triax::report
