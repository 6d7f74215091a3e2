#include "fit/fit_text.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "fit/criteria.hpp"

namespace triax::fit {
namespace {

// A YAML number: "%.10g" (ten digits: far below any standard error, and
// readable), YAML's own spellings for the non-finite.
std::string number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::string list(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t k = 0; k < values.size(); ++k) text += (k ? ", " : "") + number(values[k]);
  return text + "]";
}

// "\"...\"" with the two characters a double-quoted YAML scalar must escape.
std::string quoted(const std::string& s) {
  std::string text = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') text += '\\';
    text += c;
  }
  return text + "\"";
}

template <class Criterion>
void parameters(std::ostringstream& out, const LeastSquaresFit& fit, const char* indent) {
  for (std::size_t k = 0; k < Criterion::kParameters; ++k)
    out << indent << Criterion::kNames[k] << ": {value: " << number(fit.values[k])
        << ", stderr: " << number(fit.standard_errors[k]) << "}\n";
  out << indent << "r2: " << number(fit.r2) << "\n"
      << indent << "rmse: " << number(fit.rmse) << "\n"
      << indent << "points: " << fit.points << "\n";
}

// "value ± stderr" with the stderr to two significant digits.
std::string estimate(const LeastSquaresFit& fit, std::size_t k) {
  char text[64];
  std::snprintf(text, sizeof text, "%.5g ± %.2g", fit.values[k], fit.standard_errors[k]);
  return text;
}

}  // namespace

std::string fit_yaml(const FailureCriteriaFit& fit) {
  std::ostringstream out;
  out << "# triax-fit: Eqs. 9 and 10 (PHYSICS.md, Failure criteria), sigma_c in kPa, f_c a fraction;\n"
         "# residuals are observed - fitted, in the order of peaks below.\n";
  if (fit.eq10) {
    out << "eq10:\n";
    parameters<Eq10>(out, *fit.eq10, "  ");
    out << "  residuals: " << list(fit.eq10->residuals) << "\n";
  } else {
    out << "eq10: null\neq10_skipped: " << quoted(fit.eq10_skipped) << "\n";
  }
  out << (fit.eq9.empty() ? "eq9: []\n" : "eq9:\n");
  for (const Eq9Fit& e : fit.eq9) {
    out << "  - fines_content: " << number(e.group.fines_content) << "\n";
    parameters<Eq9>(out, e.fit, "    ");
    out << "    distinct_pressures: " << e.distinct_pressures << "\n"
        << "    residuals: " << list(e.fit.residuals) << "\n";
  }
  out << (fit.eq9_undetermined.empty() ? "eq9_undetermined: []\n" : "eq9_undetermined:\n");
  for (const Eq9Undetermined& u : fit.eq9_undetermined)
    out << "  - {fines_content: " << number(u.group.fines_content) << ", points: " << u.group.members.size()
        << ", reason: " << quoted(u.reason) << "}\n";
  if (fit.trends)
    out << "trends: {p1_slope_kpa: " << number(fit.trends->p1_slope_kpa)
        << ", eta0_slope: " << number(fit.trends->eta0_slope)
        << ", p1_decreasing: " << (fit.trends->p1_decreasing ? "true" : "false")
        << ", eta0_increasing: " << (fit.trends->eta0_increasing ? "true" : "false") << "}\n";
  else
    out << "trends: null\n";
  std::vector<double> f, sigma, eta;
  for (const Peak& p : fit.peaks) {
    f.push_back(p.fines_content);
    sigma.push_back(p.confining_pressure_kpa);
    eta.push_back(p.peak_stress_ratio);
  }
  out << "peaks:\n  fines_content: " << list(f) << "\n  confining_pressure_kpa: " << list(sigma)
      << "\n  peak_stress_ratio: " << list(eta) << "\n";
  return out.str();
}

std::string fit_summary(const FailureCriteriaFit& fit) {
  std::ostringstream out;
  char line[256];
  if (fit.eq10) {
    const LeastSquaresFit& e = *fit.eq10;
    std::snprintf(line, sizeof line, "Eq. 10: eta_p = A exp(-sigma_c / (a_f f_c + b_f)) + c_f f_c + eta_f, "
                                     "R^2 = %.4f over %zu peaks\n", e.r2, e.points);
    out << line;
    for (std::size_t k = 0; k < Eq10::kParameters; ++k)
      out << "  " << Eq10::kNames[k] << " = " << estimate(e, k) << "\n";
  } else {
    out << "Eq. 10: not fitted: " << fit.eq10_skipped << "\n";
  }
  out << "Eq. 9: eta_p = A1 exp(-sigma_c / p1) + eta0, per fines content\n";
  for (const Eq9Fit& g : fit.eq9) {
    std::snprintf(line, sizeof line, "  f_c = %.4f: A1 = %s, p1 = %s kPa, eta0 = %s, R^2 = %.4f (%zu peaks)\n",
                  g.group.fines_content, estimate(g.fit, Eq9::A1).c_str(), estimate(g.fit, Eq9::p1_kpa).c_str(),
                  estimate(g.fit, Eq9::eta0).c_str(), g.fit.r2, g.fit.points);
    out << line;
  }
  for (const Eq9Undetermined& u : fit.eq9_undetermined) {
    std::snprintf(line, sizeof line, "  f_c = %.4f: undetermined (%zu peaks): ", u.group.fines_content,
                  u.group.members.size());
    out << line << u.reason << "\n";
  }
  if (fit.trends) {
    std::snprintf(line, sizeof line,
                  "  trends with f_c: p1 %+.4g kPa per unit f_c (%s), eta0 %+.4g per unit f_c (%s)\n",
                  fit.trends->p1_slope_kpa, fit.trends->p1_decreasing ? "decreasing" : "not monotonically decreasing",
                  fit.trends->eta0_slope, fit.trends->eta0_increasing ? "increasing" : "not monotonically increasing");
    out << line;
  }
  return out.str();
}

}  // namespace triax::fit
