#pragma once
// triax-report: the study's figures regenerated from a run's artifacts and
// one page that sets this run beside the paper's numbers (data/), with the
// provenance of every number (README.md, "triax-report").
//
// Input (--in, any number, any order): the artifacts of triax-pack,
// triax-consolidate, triax-shear, triax-micro and at most one triax-fit,
// recognised by their "program" attribute. A figure whose artifacts are
// missing is listed as not drawn.
//
// Output (--out): a folder. `--out DIR` writes DIR/ holding report.h5;
// `--out NAME.h5` (how the pipeline runner calls every stage) writes
// NAME.h5 and the folder NAME/ beside it. The folder holds
//   report.md, report.html   the page (tables, then the figures)
//   figures/<name>.svg/.png   every figure, drawn by gnuplot
//   figures/<name>.gp         its self-contained gnuplot script
// The folder is written under a temporary name and renamed when complete;
// a failed run leaves an existing report untouched.
//
// Keys: report.curve_pressures_kpa ([20, 200]: Figs. 10 and 14 at the
// sheared pressures nearest these), report.subnetwork_fines ([0.05, 0.2]:
// Figs. 14 and 15 for the fines contents nearest these), report.
// coordination_pressure_kpa (100: Fig. 6), report.fines_content_tolerance
// (0.01: a run's f_c matches the paper's within it), report.figures (true;
// false writes the tables without drawing, for machines without gnuplot).
//
// Exit status: 0 done; 2 bad input (a key out of range, a file that is not
// a triax artifact, a repeated test); 1 anything else (gnuplot missing or
// failing).
#include "stage/stage_options.hpp"

namespace triax::stage {

int run_report_stage(const StageOptions& options);

}  // namespace triax::stage
