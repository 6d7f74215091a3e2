#pragma once
// triax-fit: the failure criteria fitted to the peaks of shear tests
// (PHYSICS.md, "Failure criteria"; lib/fit/failure_criteria.hpp for what
// the data must give).
//
// Input (--in, repeatable, any mix): triax-shear artifacts (one peak each:
// root attributes peak_stress_ratio, confining_pressure in Pa,
// fines_content) and CSVs of peaks (columns fines_content,
// confining_pressure_kpa, peak_stress_ratio); an input is HDF5 if it starts
// with the HDF5 signature, else a CSV.
// Keys: fit.fines_content_tolerance (0.01, [0, 0.5): peaks within it of a
// group's smallest f_c form one Eq. 9 group), fit.require_eq10 (false:
// with a single fines content Eq. 10 is skipped with a warning; true:
// refused). material.* and numerics.* are left to the simulation stages.
// Output: --out (fit.h5, lib/fit/fit_artifact.hpp) and beside it fit.yaml
// (--out with ".h5" replaced by ".yaml", else ".yaml" appended;
// lib/fit/fit_text.hpp); a summary on stdout. No run record: it takes
// milliseconds. Exit status 0, 2 bad input or data that do not determine a
// criterion, 1 anything else.
#include <string>

#include "stage/stage_options.hpp"

namespace triax::stage {

// fit.yaml's path for an --out.
std::string fit_yaml_path_for(const std::string& out_path);

int run_fit_stage(const StageOptions& options);

}  // namespace triax::stage
