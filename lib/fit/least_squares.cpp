#include "fit/least_squares.hpp"

#include <ceres/ceres.h>

#include <Eigen/SVD>

#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "core/input_error.hpp"
#include "fit/criteria.hpp"

namespace triax::fit {
namespace {

// One peak's residual, observed - model. A trial point whose decay pressure
// is not positive at this peak's f_c is refused (returning false makes
// Ceres reject the step and shrink its trust region), so the solve never
// leaves the model's domain and the residuals stay finite.
template <class Criterion>
struct PeakResidual {
  double fines_content;
  double sigma_kpa;
  double eta;

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    if (!(Criterion::decay_kpa(q, fines_content) > 0.0)) return false;
    residual[0] = T(eta) - Criterion::stress_ratio(q, fines_content, sigma_kpa);
    return true;
  }
};

template <class Criterion>
using Parameters = std::array<double, Criterion::kParameters>;

template <class Criterion>
void add_residuals(ceres::Problem& problem, const std::vector<Peak>& peaks, double* q) {
  using Cost = ceres::AutoDiffCostFunction<PeakResidual<Criterion>, 1, Criterion::kParameters>;
  for (const Peak& p : peaks)
    problem.AddResidualBlock(
        new Cost(new PeakResidual<Criterion>{p.fines_content, p.confining_pressure_kpa, p.peak_stress_ratio}),
        nullptr, q);
}

template <class Criterion>
double ssr_at(const std::vector<Peak>& peaks, const double* q) {
  double ssr = 0.0;
  for (const Peak& p : peaks) {
    if (!(Criterion::decay_kpa(q, p.fines_content) > 0.0)) return std::numeric_limits<double>::infinity();
    const double r = p.peak_stress_ratio - Criterion::stress_ratio(q, p.fines_content, p.confining_pressure_kpa);
    ssr += r * r;
  }
  return std::isfinite(ssr) ? ssr : std::numeric_limits<double>::infinity();
}

// (sigma_min / sigma_max)^2 of the Jacobian with its columns scaled to unit
// length: the reciprocal condition number of J^T J, independent of the
// parameters' units (kPa or MPa for p1 must not decide whether p1 is
// determined). Below the bound, some combination of parameters is not
// determined by the data (e.g. p1 when A1 = 0, or a_f and b_f when all f_c
// are nearly equal); a zero column (a parameter without influence) is 0.
constexpr double kMinReciprocalCondition = 1e-12;

double reciprocal_condition(ceres::Problem& problem) {
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(ceres::Problem::EvaluateOptions(), nullptr, nullptr, nullptr, &crs)) return 0.0;
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r)
    for (int k = crs.rows[static_cast<std::size_t>(r)]; k < crs.rows[static_cast<std::size_t>(r) + 1]; ++k)
      jacobian(r, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
  for (Eigen::Index c = 0; c < jacobian.cols(); ++c) {
    const double norm = jacobian.col(c).norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return 0.0;
    jacobian.col(c) /= norm;
  }
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian).singularValues();
  const double ratio = sigma(sigma.size() - 1) / sigma(0);
  return ratio * ratio;
}

ceres::Solver::Options solver_options() {
  ceres::Solver::Options o;
  o.linear_solver_type = ceres::DENSE_QR;  // a handful of parameters
  o.num_threads = 1;                       // the same bits every run
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.max_num_iterations = 1000;
  // Tight: noise-free data must give the parameters back to ~1e-9.
  o.function_tolerance = 1e-15;
  o.gradient_tolerance = 1e-16;
  o.parameter_tolerance = 1e-14;
  return o;
}

template <class Criterion>
LeastSquaresFit least_squares(const std::vector<Peak>& peaks, const std::vector<Parameters<Criterion>>& starts,
                              const std::string& what) {
  constexpr std::size_t P = Criterion::kParameters;
  // Ceres aborts on misuse, so everything it is handed is checked first.
  if (peaks.size() <= P)
    throw std::logic_error(what + ": " + std::to_string(peaks.size()) + " peaks for " + std::to_string(P) +
                           " parameters (the caller checks n > p)");
  LeastSquaresFit out;
  Parameters<Criterion> best{};
  double best_ssr = std::numeric_limits<double>::infinity();
  std::string last_failure = "no usable starting value";
  for (std::size_t s = 0; s < starts.size(); ++s) {
    Parameters<Criterion> q = starts[s];
    if (!std::isfinite(ssr_at<Criterion>(peaks, q.data()))) continue;  // outside the domain
    ceres::Problem problem;
    add_residuals<Criterion>(problem, peaks, q.data());
    ceres::Solver::Summary summary;
    ceres::Solve(solver_options(), &problem, &summary);
    const double ssr = ssr_at<Criterion>(peaks, q.data());
    if (!summary.IsSolutionUsable() || !std::isfinite(ssr)) {
      last_failure = summary.message;
      continue;
    }
    if (ssr < best_ssr) {
      best_ssr = ssr;
      best = q;
      out.start = s;
      out.iterations = static_cast<int>(summary.iterations.size());
    }
  }
  if (!std::isfinite(best_ssr)) throw std::runtime_error(what + ": the least-squares solve failed: " + last_failure);

  // (J^T J)^-1 at the solution, by SVD. A (nearly) rank-deficient J means a
  // parameter combination the data do not constrain: refused here, on the
  // unit-free scaled J. ceres::Covariance's own test is on the unscaled J
  // (so it depends on units) and logs through glog to stderr before
  // failing: its bound is set far below ours so that ours decides.
  ceres::Problem problem;
  add_residuals<Criterion>(problem, peaks, best.data());
  const double condition = reciprocal_condition(problem);
  if (!(condition >= kMinReciprocalCondition)) {
    std::ostringstream m;
    m << what << ": the data do not determine the parameters (the covariance is singular: J^T J has reciprocal "
      << "condition number " << condition << " < " << kMinReciprocalCondition << " at the solution)";
    throw InputError(m.str());
  }
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.num_threads = 1;
  co.min_reciprocal_condition_number = 1e-40;
  ceres::Covariance covariance(co);
  const std::vector<std::pair<const double*, const double*>> blocks = {{best.data(), best.data()}};
  std::array<double, P * P> inverse{};
  if (!covariance.Compute(blocks, &problem) ||
      !covariance.GetCovarianceBlock(best.data(), best.data(), inverse.data()))
    throw InputError(what + ": the data do not determine the parameters (ceres::Covariance found J^T J singular)");

  const double n = static_cast<double>(peaks.size());
  out.points = peaks.size();
  out.values.assign(best.begin(), best.end());
  out.ssr = best_ssr;
  out.residual_variance = best_ssr / (n - static_cast<double>(P));
  out.rmse = std::sqrt(best_ssr / n);
  double mean = 0.0;
  for (const Peak& p : peaks) mean += p.peak_stress_ratio;
  mean /= n;
  double sst = 0.0;
  for (const Peak& p : peaks) {
    sst += (p.peak_stress_ratio - mean) * (p.peak_stress_ratio - mean);
    out.residuals.push_back(p.peak_stress_ratio -
                            Criterion::stress_ratio(best.data(), p.fines_content, p.confining_pressure_kpa));
  }
  out.r2 = sst > 0.0 ? 1.0 - best_ssr / sst : std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < P * P; ++k) out.covariance.push_back(out.residual_variance * inverse[k]);
  for (std::size_t k = 0; k < P; ++k) {
    const double variance = out.covariance[k * P + k];
    if (!(variance >= 0.0) || !std::isfinite(variance))
      throw InputError(what + ": the data do not determine " + Criterion::kNames[k] +
                       " (its variance is not a finite non-negative number)");
    out.standard_errors.push_back(std::sqrt(variance));
  }
  return out;
}

}  // namespace

LeastSquaresFit least_squares_eq9(const std::vector<Peak>& peaks, const std::vector<std::array<double, 3>>& starts,
                                  const std::string& what) {
  return least_squares<Eq9>(peaks, starts, what);
}

LeastSquaresFit least_squares_eq10(const std::vector<Peak>& peaks, const std::vector<std::array<double, 5>>& starts,
                                   const std::string& what) {
  return least_squares<Eq10>(peaks, starts, what);
}

}  // namespace triax::fit
