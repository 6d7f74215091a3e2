#include "fit/fit_artifact.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "fit/criteria.hpp"

namespace triax::fit {
namespace {

constexpr const char* kEq9CovarianceUnits = "products of the parameter units (p1_kpa in kPa, A1 and eta0 in 1)";
constexpr const char* kEq10CovarianceUnits =
    "products of the parameter units (a_f_kpa and b_f_kpa in kPa, A, c_f and eta_f in 1)";

template <class Criterion>
void write_fit(io::ArtifactWriter& writer, const std::string& group, const LeastSquaresFit& fit,
               const char* covariance_units) {
  for (std::size_t k = 0; k < Criterion::kParameters; ++k) {
    writer.set_attribute(group, Criterion::kNames[k], fit.values[k]);
    writer.set_attribute(group, std::string(Criterion::kNames[k]) + "_stderr", fit.standard_errors[k]);
  }
  writer.set_attribute(group, "r2", fit.r2);
  writer.set_attribute(group, "rmse", fit.rmse);
  writer.set_attribute(group, "ssr", fit.ssr);
  writer.set_attribute(group, "residual_variance", fit.residual_variance);
  writer.set_attribute(group, "points", fit.points);
  const std::uint64_t p = Criterion::kParameters;
  writer.write_doubles(group + "/covariance", {p, p}, fit.covariance, covariance_units);
  writer.write_doubles(group + "/residuals", {fit.residuals.size()}, fit.residuals, "1");
}

}  // namespace

void write_fit_artifact(io::ArtifactWriter& writer, const FailureCriteriaFit& fit) {
  const std::size_t n = fit.peaks.size();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  // Peaks of an undetermined group (fit.undetermined = skip): group -1, no Eq. 9 residual.
  std::vector<double> group_of(n, -1.0), eq9_residual(n, kNaN), eq10_residual(n, kNaN);
  for (std::size_t g = 0; g < fit.eq9.size(); ++g)
    for (std::size_t m = 0; m < fit.eq9[g].group.members.size(); ++m) {
      const std::size_t row = fit.eq9[g].group.members[m];
      group_of[row] = static_cast<double>(g);
      eq9_residual[row] = fit.eq9[g].fit.residuals[m];
    }
  if (fit.eq10) eq10_residual = fit.eq10->residuals;
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < n; ++k) {
    const Peak& p = fit.peaks[k];
    rows.push_back({p.fines_content, p.confining_pressure_kpa, p.peak_stress_ratio, group_of[k],
                    static_cast<double>(p.input), eq9_residual[k], eq10_residual[k]});
  }
  writer.write_table("/peaks",
                     {"fines_content", "confining_pressure_kpa", "peak_stress_ratio", "group", "input",
                      "eq9_residual", "eq10_residual"},
                     rows, {"1", "kPa", "1", "1", "1", "1", "1"});

  writer.set_attribute("/", "stage", "fit");
  writer.set_attribute("/", "peaks", n);
  writer.set_attribute("/", "fines_contents", fit.eq9.size());
  writer.set_attribute("/", "eq10_fitted", fit.eq10 ? 1 : 0);
  if (!fit.eq10) writer.set_attribute("/", "eq10_skipped", fit.eq10_skipped);

  writer.create_group("/eq9");
  writer.set_attribute("/eq9", "groups", fit.eq9.size());
  writer.set_attribute("/eq9", "undetermined_groups", fit.eq9_undetermined.size());
  if (fit.trends) {
    writer.set_attribute("/eq9", "p1_slope_kpa", fit.trends->p1_slope_kpa);
    writer.set_attribute("/eq9", "eta0_slope", fit.trends->eta0_slope);
    writer.set_attribute("/eq9", "p1_decreasing", fit.trends->p1_decreasing ? 1 : 0);
    writer.set_attribute("/eq9", "eta0_increasing", fit.trends->eta0_increasing ? 1 : 0);
  }
  for (std::size_t g = 0; g < fit.eq9.size(); ++g) {
    const Eq9Fit& e = fit.eq9[g];
    const std::string group = "/eq9/" + std::to_string(g);
    writer.create_group(group);
    writer.set_attribute(group, "fines_content", e.group.fines_content);
    writer.set_attribute(group, "distinct_pressures", e.distinct_pressures);
    write_fit<Eq9>(writer, group, e.fit, kEq9CovarianceUnits);
    const std::vector<std::int32_t> members(e.group.members.begin(), e.group.members.end());
    writer.write_int32s(group + "/rows", {members.size()}, members, "1");
  }
  writer.create_group("/eq9_undetermined");
  for (std::size_t g = 0; g < fit.eq9_undetermined.size(); ++g) {
    const Eq9Undetermined& u = fit.eq9_undetermined[g];
    const std::string group = "/eq9_undetermined/" + std::to_string(g);
    writer.create_group(group);
    writer.set_attribute(group, "fines_content", u.group.fines_content);
    writer.set_attribute(group, "points", u.group.members.size());
    writer.set_attribute(group, "reason", u.reason);
  }
  if (fit.eq10) {
    writer.create_group("/eq10");
    write_fit<Eq10>(writer, "/eq10", *fit.eq10, kEq10CovarianceUnits);
  }
}

}  // namespace triax::fit
