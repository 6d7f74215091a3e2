#pragma once
// Peaks made from known criterion parameters on the study's grid (PHYSICS.md,
// Protocol: 7 fines contents x 10 confining pressures), with optional
// Gaussian noise from a fixed seed, for the fit tests and the stage test.
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fit/criteria.hpp"
#include "fit/peaks.hpp"
#include "io/state_file.hpp"

namespace triax::fit::testing {

inline const std::vector<double> kStudyFines = {0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30};
inline const std::vector<double> kStudyPressuresKpa = {10, 20, 50, 100, 200, 300, 400, 600, 800, 1000};

// The study's published Eq. 10 fit (data/eq10_published_fit.yaml).
inline constexpr std::array<double, 5> kPublishedEq10 = {-0.2740, -591.0, 247.0, 1.04, 1.178};
// Another plausible set: a peak ratio that falls with confinement (A > 0),
// a decay that grows with f_c and a level that falls with it.
inline constexpr std::array<double, 5> kFallingEq10 = {0.30, 300.0, 100.0, -0.5, 1.30};

// N(0, sigma^2) by Box-Muller on std::mt19937_64 (whose sequence the
// standard fixes), so that a seed gives the same noise on every library.
class GaussianNoise {
 public:
  GaussianNoise(std::uint64_t seed, double sigma) : rng_(seed), sigma_(sigma) {}
  double operator()() {
    const double u1 = static_cast<double>((rng_() >> 11) + 1) * 0x1p-53;  // (0, 1]
    const double u2 = static_cast<double>(rng_() >> 11) * 0x1p-53;        // [0, 1)
    return sigma_ * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 rng_;
  double sigma_;
};

// One peak per (f_c, sigma_c) of the grids, eta from Criterion with
// parameters q plus noise (sigma 0: none), in grid order.
template <class Criterion>
std::vector<Peak> synthetic_peaks(const std::array<double, Criterion::kParameters>& q,
                                  const std::vector<double>& fines, const std::vector<double>& pressures_kpa,
                                  double noise_sigma = 0.0, std::uint64_t seed = 1) {
  GaussianNoise noise(seed, noise_sigma);
  std::vector<Peak> peaks;
  for (double f : fines)
    for (double s : pressures_kpa) {
      const double eta = Criterion::stress_ratio(q.data(), f, s) + (noise_sigma > 0 ? noise() : 0.0);
      peaks.push_back({f, s, eta, 0, "synthetic"});
    }
  return peaks;
}

inline std::vector<Peak> study_peaks(const std::array<double, 5>& eq10, double noise_sigma = 0.0,
                                     std::uint64_t seed = 1) {
  return synthetic_peaks<Eq10>(eq10, kStudyFines, kStudyPressuresKpa, noise_sigma, seed);
}

// The peaks as a CSV in the documented columns, shuffled column order and
// an extra column to show that neither matters.
inline void write_peaks_csv(const std::string& path, const std::vector<Peak>& peaks) {
  std::ofstream out(path);
  out << "peak_stress_ratio,test,fines_content,confining_pressure_kpa\n";
  char line[160];
  for (std::size_t k = 0; k < peaks.size(); ++k) {
    std::snprintf(line, sizeof line, "%.17g,t%zu,%.17g,%.17g\n", peaks[k].peak_stress_ratio, k,
                  peaks[k].fines_content, peaks[k].confining_pressure_kpa);
    out << line;
  }
}

// A shear artifact's root as triax-shear writes it (the attributes triax-fit
// reads; confining_pressure in Pa), under another stage name if asked.
inline std::string write_shear_artifact(const std::string& path, double fines, double pressure_kpa, double peak,
                                        const std::string& stage = "shear") {
  io::ArtifactWriter writer(path, io::Provenance{"fit tests", "v0", "", {}});
  writer.set_attribute("/", "stage", stage);
  writer.set_attribute("/", "fines_content", fines);
  writer.set_attribute("/", "confining_pressure", pressure_kpa * 1e3);
  writer.set_attribute("/", "peak_stress_ratio", peak);
  writer.commit();
  return path;
}

}  // namespace triax::fit::testing
