#pragma once
// The convergence report (report.layout: convergence): the same tests run
// at several inertial numbers or cell sizes (and seeds), read from their
// triax-shear artifacts, grouped, and set side by side, so that a reader
// sees where the peak stress ratio stops moving with the rate and how it
// and its scatter change with the cell; and, as the study's Figs. 11 and
// 16 show them, every such test's stress-ratio curves, the total and the
// C-C, C-F and F-F contact networks'. pipeline/convergence-rate.yaml,
// convergence-size.yaml, larger-cells.yaml and medium-dense.yaml end in it.
#include <cstddef>
#include <string>
#include <vector>

#include "report/figure.hpp"
#include "report/report_tables.hpp"
#include "report/study_inputs.hpp"

namespace triax::report {

// One shear test, with what it varies.
struct ConvergenceRun {
  std::size_t input = 0;          // --in index
  double fines_content = 0;       // measured mass fraction
  double confining_pressure = 0;  // Pa
  // The inertial number the rate was set from (shear.inertial_number), or,
  // for a test run at a given rate, the largest the test recorded.
  double inertial_number = 0;
  double strain_rate = 0;         // 1/s
  double cell_over_d_max = 0;     // cube root of the cell volume at the start of the shear / largest diameter
  long particles = 0;
  double initial_void_ratio = 0;  // at the start of the shear
  double peak_stress_ratio = 0, peak_axial_strain = 0;
  double final_axial_strain = 0, final_stress_ratio = 0, final_volumetric_strain = 0;
  long fine_particles = 0;
  // The sheared state's material.stiffness_reading, with its k0 when not
  // the study's 400 MPa ("ball_property, k0 800 MPa"): a test run with
  // another stiffness is another test (its own lines, rows and curves).
  std::string stiffness = "ball_property";
  // Along the test (/history): the walls' stress ratio and the ball-ball
  // networks' in the paper's form (Eqs. 6-8: von Mises deviator over the
  // specimen's p; subnetwork_shares.hpp). The network columns are empty
  // for a test recorded without them.
  std::vector<double> axial_strain, stress_ratio, stress_ratio_cc, stress_ratio_cf, stress_ratio_ff;

  bool has_networks() const { return !stress_ratio_cc.empty(); }
};

// Every --in must be a triax-shear artifact (InputError naming the file if
// not). `files` gets each input's hash and program version, as the study
// report's inputs table lists them.
std::vector<ConvergenceRun> read_convergence_runs(const std::vector<std::string>& paths,
                                                  std::vector<InputArtifact>& files);

// Tests at one fines content, pressure, stiffness, inertial number
// and cell size:
// cells within 10 % of each other are one size (the pack makes a cell
// within 5 % of its target; seeds differ by less), and the group's runs
// are its seeds.
struct ConvergenceGroup {
  std::size_t test = 0;  // equal for the groups of one fines content, pressure and stiffness
  double fines_content = 0, pressure_kpa = 0, inertial_number = 0;
  std::string stiffness;
  double cell_over_d_max = 0;  // the runs' mean
  std::vector<std::size_t> runs;  // indices into the run list
  double particles = 0;           // mean
  double initial_void_ratio = 0;  // mean
  double peak_mean = 0, peak_sd = 0;  // sample standard deviation (0 for one run)
  double peak_strain_mean = 0, final_stress_ratio_mean = 0, final_volumetric_strain_mean = 0;
  // The peak's difference from the group at the same fines content and
  // pressure with the smallest I on the same cell, and from the one with
  // the largest cell at the same I (0 for those groups themselves).
  double peak_minus_slowest = 0, peak_minus_largest = 0;
};

// Sorted by test (fines content and pressure, in that order), cell size,
// then I decreasing.
std::vector<ConvergenceGroup> group_convergence_runs(const std::vector<ConvergenceRun>& runs, double fines_tolerance);

struct ConvergencePlan {
  std::vector<TextTable> tables;
  // convergence_rate and/or convergence_size, then curves_<fc>_<p> for
  // every test (fines content and pressure) run more than once
  std::vector<Figure> figures;
  std::vector<std::string> not_drawn;
};

// The C-C, C-F and F-F networks' stress ratios (von Mises form) at the
// history row nearest the peak; NaN for a test without those columns.
struct NetworksAtPeak {
  double cc, cf, ff;
};
NetworksAtPeak networks_at_peak(const ConvergenceRun& run);

ConvergencePlan convergence_plan(const std::vector<ConvergenceRun>& runs, const std::vector<ConvergenceGroup>& groups,
                                 const std::vector<InputArtifact>& files);

}  // namespace triax::report
