#include "fit/starting_values.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>


namespace triax::fit {
namespace {

// The linear part of a criterion for fixed decay pressures (one per peak):
// eta = c0 exp(-sigma / decay) [+ c1 f_c] + c_last, by column-pivoted QR
// (a decay far above the pressures makes the exponential column nearly
// constant; QR still gives the least-squares answer).
struct LinearPart {
  Eigen::VectorXd coefficients;
  double ssr = 0.0;
};

template <typename Decay>
LinearPart linear_part(const std::vector<Peak>& peaks, Decay decay_kpa, bool with_fines) {
  const auto n = static_cast<Eigen::Index>(peaks.size());
  Eigen::MatrixXd design(n, with_fines ? 3 : 2);
  Eigen::VectorXd eta(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Peak& p = peaks[static_cast<std::size_t>(i)];
    design(i, 0) = std::exp(-p.confining_pressure_kpa / decay_kpa(p));
    if (with_fines) design(i, 1) = p.fines_content;
    design(i, design.cols() - 1) = 1.0;
    eta(i) = p.peak_stress_ratio;
  }
  LinearPart out;
  out.coefficients = design.colPivHouseholderQr().solve(eta);
  out.ssr = (design * out.coefficients - eta).squaredNorm();
  if (!std::isfinite(out.ssr)) out.ssr = std::numeric_limits<double>::infinity();
  return out;
}

DecayScan scan_with(const std::vector<Peak>& peaks, std::size_t per_decade) {
  const auto [lo, hi] = std::minmax_element(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.confining_pressure_kpa < b.confining_pressure_kpa;
  });
  DecayScan scan;
  scan.lo_kpa = lo->confining_pressure_kpa / 10.0;
  scan.hi_kpa = hi->confining_pressure_kpa * 10.0;
  const double decades = std::log10(scan.hi_kpa / scan.lo_kpa);
  scan.points = static_cast<std::size_t>(std::ceil(decades * static_cast<double>(per_decade))) + 1;
  return scan;
}

std::pair<double, double> fines_range(const std::vector<Peak>& peaks) {
  const auto [lo, hi] = std::minmax_element(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.fines_content < b.fines_content;
  });
  return {lo->fines_content, hi->fines_content};
}

}  // namespace

double DecayScan::at(std::size_t k) const {
  if (k + 1 >= points) return hi_kpa;  // exactly the end, not a rounding away from it
  return lo_kpa * std::pow(hi_kpa / lo_kpa, static_cast<double>(k) / static_cast<double>(points - 1));
}

DecayScan decay_scan_for(const std::vector<Peak>& peaks) { return scan_with(peaks, kPointsPerDecade); }

Eq9Start eq9_start(const std::vector<Peak>& peaks) {
  Eq9Start best;
  best.scan = decay_scan_for(peaks);
  best.ssr = std::numeric_limits<double>::infinity();
  std::size_t best_k = 0;
  for (std::size_t k = 0; k < best.scan.points; ++k) {
    const double p1 = best.scan.at(k);
    const LinearPart part = linear_part(peaks, [p1](const Peak&) { return p1; }, false);
    if (part.ssr < best.ssr) {  // strict: the first of equal ones, deterministically
      best.ssr = part.ssr;
      best.parameters = {part.coefficients(0), p1, part.coefficients(1)};
      best_k = k;
    }
  }
  best.at_edge = best_k == 0 || best_k + 1 == best.scan.points;
  return best;
}

std::optional<std::array<double, 5>> eq10_start_from_eq9(const std::vector<Peak>& peaks,
                                                          const std::vector<Eq9Point>& eq9) {
  if (eq9.size() < 2) return std::nullopt;
  std::vector<double> f, p1;
  for (const Eq9Point& g : eq9) {
    f.push_back(g.fines_content);
    p1.push_back(g.p1_kpa);
  }
  const Line decay = regression_line(f, p1);
  const auto positive = [&](const Peak& p) { return decay.slope * p.fines_content + decay.intercept > 0.0; };
  if (!std::all_of(peaks.begin(), peaks.end(), positive)) return std::nullopt;
  const LinearPart part = linear_part(
      peaks, [&](const Peak& p) { return decay.slope * p.fines_content + decay.intercept; }, true);
  if (!std::isfinite(part.ssr)) return std::nullopt;
  return std::array<double, 5>{part.coefficients(0), decay.slope, decay.intercept, part.coefficients(1),
                               part.coefficients(2)};
}

std::array<double, 5> eq10_start_by_scan(const std::vector<Peak>& peaks) {
  const DecayScan scan = scan_with(peaks, kEq10PointsPerDecade);
  const auto [f_lo, f_hi] = fines_range(peaks);
  std::array<double, 5> best{};
  double best_ssr = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scan.points; ++i) {
    for (std::size_t j = 0; j < scan.points; ++j) {
      // The decay through (f_lo, scan.at(i)) and (f_hi, scan.at(j)).
      const double a_f = (scan.at(j) - scan.at(i)) / (f_hi - f_lo);
      const double b_f = scan.at(i) - a_f * f_lo;
      const LinearPart part = linear_part(peaks, [&](const Peak& p) { return a_f * p.fines_content + b_f; }, true);
      if (part.ssr < best_ssr) {
        best_ssr = part.ssr;
        best = {part.coefficients(0), a_f, b_f, part.coefficients(1), part.coefficients(2)};
      }
    }
  }
  return best;
}

Line regression_line(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0.0, my = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mx += x[k];
    my += y[k];
  }
  mx /= n;
  my /= n;
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxy += (x[k] - mx) * (y[k] - my);
    sxx += (x[k] - mx) * (x[k] - mx);
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  return {slope, my - slope * mx};
}

}  // namespace triax::fit
