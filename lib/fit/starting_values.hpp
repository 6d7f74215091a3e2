#pragma once
// Starting values for the nonlinear fits, from the data themselves (not
// constants tuned to one data set). Both criteria are linear in all their
// parameters but the decay pressure, so for a fixed decay pressure the best
// linear part is one small linear least-squares solve ("variable
// projection"): scan the decay pressure on a log grid, keep the best.
#include <array>
#include <optional>
#include <vector>

#include "fit/peaks.hpp"

namespace triax::fit {

// The decay pressures scanned: a log grid from a tenth of the smallest to
// ten times the largest confining pressure, kPointsPerDecade a decade.
struct DecayScan {
  double lo_kpa = 0.0;
  double hi_kpa = 0.0;
  std::size_t points = 0;
  double at(std::size_t k) const;  // the k-th grid pressure, kPa
};
inline constexpr std::size_t kPointsPerDecade = 50;
DecayScan decay_scan_for(const std::vector<Peak>& peaks);

// Eq. 9 for one fines content: the best p1 of the scan with its (A1, eta0).
// at_edge: the best p1 is the scan's first or last point, i.e. the data do
// not determine p1 (no curvature: the peaks are flat, or straight over the
// pressures) and the caller refuses the fit.
struct Eq9Start {
  std::array<double, 3> parameters{};  // A1, p1_kpa, eta0
  double ssr = 0.0;
  bool at_edge = false;
  DecayScan scan;
};
Eq9Start eq9_start(const std::vector<Peak>& peaks);

// Eq. 10 from the per-fines-content Eq. 9 fits: (a_f, b_f) by a linear
// regression of p1 on f_c, then (A, c_f, eta_f) by the linear solve for
// that decay. None when that decay is not positive at every peak's f_c.
struct Eq9Point {
  double fines_content = 0.0;
  double p1_kpa = 0.0;
};
std::optional<std::array<double, 5>> eq10_start_from_eq9(const std::vector<Peak>& peaks,
                                                          const std::vector<Eq9Point>& eq9);

// Eq. 10 by a scan over the decay pressures at the smallest and at the
// largest fines content of the peaks (each on the DecayScan grid, coarser:
// kEq10PointsPerDecade): linear in f_c between them, the decay is positive
// at every f_c of the data by construction. Needs two distinct f_c.
inline constexpr std::size_t kEq10PointsPerDecade = 12;
std::array<double, 5> eq10_start_by_scan(const std::vector<Peak>& peaks);

// The slope and intercept of the unweighted least-squares line y = s x + c.
struct Line {
  double slope = 0.0;
  double intercept = 0.0;
};
Line regression_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace triax::fit
