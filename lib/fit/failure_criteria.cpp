#include "fit/failure_criteria.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/input_error.hpp"
#include "fit/criteria.hpp"
#include "fit/starting_values.hpp"

namespace triax::fit {
namespace {

constexpr std::size_t kEq9MinPressures = Eq9::kParameters + 1;
constexpr std::size_t kEq10MinFines = 2;

std::string fines_label(double f) {
  char text[64];
  std::snprintf(text, sizeof text, "f_c = %.4g", f);
  return text;
}

std::vector<double> distinct_pressures(const std::vector<Peak>& peaks) {
  std::vector<double> p;
  for (const Peak& peak : peaks) p.push_back(peak.confining_pressure_kpa);
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  return p;
}

Eq9Fit fit_eq9(const std::vector<Peak>& all, const FinesGroup& group, double tolerance) {
  std::vector<Peak> peaks;
  for (std::size_t k : group.members) peaks.push_back(all[k]);
  const std::string what = "Eq. 9 at " + fines_label(group.fines_content) + " (" +
                           describe_sources(all, group.members) + ")";
  const std::vector<double> pressures = distinct_pressures(peaks);
  if (pressures.size() < kEq9MinPressures) {
    std::ostringstream m;
    m << what << ": " << pressures.size() << " distinct confining pressure" << (pressures.size() == 1 ? "" : "s")
      << " (";
    for (std::size_t k = 0; k < pressures.size(); ++k) m << (k ? ", " : "") << pressures[k];
    m << " kPa); Eq. 9 needs at least " << kEq9MinPressures
      << " per fines content (3 parameters and a residual). Peaks within fit.fines_content_tolerance = " << tolerance
      << " of each other count as one fines content";
    throw InputError(m.str());
  }
  const auto [lo, hi] = std::minmax_element(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) {
    return a.peak_stress_ratio < b.peak_stress_ratio;
  });
  if (hi->peak_stress_ratio - lo->peak_stress_ratio <= 1e-12 * hi->peak_stress_ratio) {
    std::ostringstream m;
    m << what << ": the peaks do not determine p1 and A1: the peak stress ratio is " << hi->peak_stress_ratio
      << " at every pressure";
    throw InputError(m.str());
  }
  const Eq9Start start = eq9_start(peaks);
  if (start.at_edge) {
    std::ostringstream m;
    m << what << ": the peaks do not determine p1: the best p1 of a scan over [" << start.scan.lo_kpa << ", "
      << start.scan.hi_kpa << "] kPa is at its " << (start.parameters[Eq9::p1_kpa] <= start.scan.lo_kpa ? "lower" : "upper")
      << " end (the peaks do not level off over the pressures, or do not change with them)";
    throw InputError(m.str());
  }
  return {group, pressures.size(), least_squares_eq9(peaks, {start.parameters}, what)};
}

bool strictly_monotonic(const std::vector<double>& y, bool increasing) {
  for (std::size_t k = 1; k < y.size(); ++k)
    if (increasing ? !(y[k] > y[k - 1]) : !(y[k] < y[k - 1])) return false;
  return true;
}

Eq9Trends trends_of(const std::vector<Eq9Fit>& eq9) {
  std::vector<double> f, p1, eta0;
  for (const Eq9Fit& g : eq9) {
    f.push_back(g.group.fines_content);
    p1.push_back(g.fit.values[Eq9::p1_kpa]);
    eta0.push_back(g.fit.values[Eq9::eta0]);
  }
  return {regression_line(f, p1).slope, regression_line(f, eta0).slope, strictly_monotonic(p1, false),
          strictly_monotonic(eta0, true)};
}

}  // namespace

std::string describe_sources(const std::vector<Peak>& peaks, const std::vector<std::size_t>& members) {
  constexpr std::size_t kShown = 3;
  std::string text;
  for (std::size_t k = 0; k < members.size() && k < kShown; ++k) text += (k ? ", " : "") + peaks[members[k]].source;
  if (members.size() > kShown) text += ", ...";
  return text + (members.size() == 1 ? "; 1 peak" : "; " + std::to_string(members.size()) + " peaks");
}

FailureCriteriaFit fit_failure_criteria(std::vector<Peak> input, const FitSettings& settings) {
  if (input.empty()) throw InputError("no peaks to fit (--in gave no tests)");
  for (const Peak& p : input)  // the readers check this; peaks made elsewhere may not have been
    if (!std::isfinite(p.fines_content) || !std::isfinite(p.confining_pressure_kpa) ||
        !std::isfinite(p.peak_stress_ratio) || !(p.confining_pressure_kpa > 0.0))
      throw InputError(p.source + ": a peak with a non-finite value or a non-positive confining pressure");
  FailureCriteriaFit out;
  out.peaks = sorted_peaks(std::move(input));
  const std::vector<FinesGroup> groups = group_by_fines_content(out.peaks, settings.fines_content_tolerance);
  const bool skip = settings.undetermined == Undetermined::skip;
  for (const FinesGroup& g : groups) {
    if (!skip) {
      out.eq9.push_back(fit_eq9(out.peaks, g, settings.fines_content_tolerance));
      continue;
    }
    try {
      out.eq9.push_back(fit_eq9(out.peaks, g, settings.fines_content_tolerance));
    } catch (const InputError& e) {
      out.eq9_undetermined.push_back({g, e.what()});
    }
  }
  if (out.eq9.size() >= 2) out.trends = trends_of(out.eq9);

  std::ostringstream why;
  if (groups.size() < kEq10MinFines)
    why << "Eq. 10 needs peaks at " << kEq10MinFines << " or more fines contents; all " << out.peaks.size()
        << " peaks are at " << fines_label(groups.front().fines_content) << " (within fit.fines_content_tolerance = "
        << settings.fines_content_tolerance << ")";
  else if (out.peaks.size() <= Eq10::kParameters)
    why << "Eq. 10 needs more than " << Eq10::kParameters << " peaks, got " << out.peaks.size();
  if (!why.str().empty()) {
    if (settings.require_eq10) throw InputError(why.str() + " (fit.require_eq10 is true)");
    out.eq10_skipped = why.str();
    return out;
  }

  // Two starts, both from the data: the Eq. 9 fits' trends (the determined
  // groups', when two or more), and a scan of the decay at the ends of the
  // f_c range; the better solution is kept.
  std::vector<std::array<double, 5>> starts;
  std::vector<Eq9Point> points;
  for (const Eq9Fit& g : out.eq9) points.push_back({g.group.fines_content, g.fit.values[Eq9::p1_kpa]});
  if (const auto from_eq9 = eq10_start_from_eq9(out.peaks, points)) starts.push_back(*from_eq9);
  starts.push_back(eq10_start_by_scan(out.peaks));
  const std::string what = "Eq. 10 (" + std::to_string(out.peaks.size()) + " peaks)";
  if (!skip || settings.require_eq10) {
    out.eq10 = least_squares_eq10(out.peaks, starts, what);
    return out;
  }
  try {
    out.eq10 = least_squares_eq10(out.peaks, starts, what);
  } catch (const InputError& e) {
    out.eq10_skipped = e.what();
  }
  return out;
}

}  // namespace triax::fit
