#pragma once
// The fit triax-fit makes: Eq. 9 per fines content, Eq. 10 over all peaks,
// and the trends of Eq. 9's p1 and eta0 with f_c (PHYSICS.md, "Failure
// criteria": the study expects p1 to fall and eta0 to rise with f_c).
//
// What the data must give, else an InputError that says what is missing:
//   - Eq. 9: at least 4 distinct confining pressures per fines content
//     (3 parameters and at least one degree of freedom), and a p1 that the
//     peaks determine (the best p1 of the scan is inside it, and the
//     covariance is regular).
//   - Eq. 10: at least 2 fines contents and more than 5 peaks. With a
//     single fines content Eq. 10 is skipped (the reason is recorded and
//     the stage warns), unless FitSettings::require_eq10, which refuses.
//
// With FitSettings::undetermined == skip (fit.undetermined: skip; for a
// half-finished study or a smoke test) nothing of that is refused: an Eq. 9
// group whose fit would throw an InputError is recorded in eq9_undetermined
// with the message as its reason, the trends are over the determined
// groups, and an Eq. 10 that cannot be fitted is skipped with its reason in
// eq10_skipped (unless require_eq10). Even a fit of nothing is a result.
#include <optional>
#include <string>
#include <vector>

#include "fit/fines_groups.hpp"
#include "fit/least_squares.hpp"
#include "fit/peaks.hpp"

namespace triax::fit {

// fit.undetermined: what a fit the data do not determine is.
enum class Undetermined {
  error,  // an InputError (the default: a study must determine its fits)
  skip,   // recorded with its reason, the rest fitted
};

struct FitSettings {
  double fines_content_tolerance = 0.01;          // fit.fines_content_tolerance
  bool require_eq10 = false;                      // fit.require_eq10
  Undetermined undetermined = Undetermined::error;  // fit.undetermined
};

struct Eq9Fit {
  FinesGroup group;  // the fines content (mean) and the peaks (indices into FailureCriteriaFit::peaks)
  std::size_t distinct_pressures = 0;
  LeastSquaresFit fit;
};

// Least-squares slopes over the Eq. 9 fits (f_c a fraction) and whether
// the values change strictly monotonically from one f_c to the next.
struct Eq9Trends {
  double p1_slope_kpa = 0.0;  // d p1 / d f_c, kPa
  double eta0_slope = 0.0;    // d eta0 / d f_c
  bool p1_decreasing = false;
  bool eta0_increasing = false;
};

// An Eq. 9 group the data do not determine (Undetermined::skip only).
struct Eq9Undetermined {
  FinesGroup group;    // as in Eq9Fit
  std::string reason;  // the InputError's message
};

struct FailureCriteriaFit {
  std::vector<Peak> peaks;  // sorted_peaks() of the input
  std::vector<Eq9Fit> eq9;  // the determined groups, ascending fines content
  std::vector<Eq9Undetermined> eq9_undetermined;  // the others, ascending fines content (skip mode)
  std::optional<Eq9Trends> trends;    // with two or more determined fines contents
  std::optional<LeastSquaresFit> eq10;
  std::string eq10_skipped;  // why eq10 is absent; empty when it is there
};

// Fits the peaks. Bad or insufficient data: InputError.
FailureCriteriaFit fit_failure_criteria(std::vector<Peak> peaks, const FitSettings& settings);

// The sources of some peaks for a message: "a.csv:2, a.csv:3, ... (12)".
std::string describe_sources(const std::vector<Peak>& peaks, const std::vector<std::size_t>& members);

}  // namespace triax::fit
