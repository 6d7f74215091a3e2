#pragma once
// The two failure criteria of PHYSICS.md ("Failure criteria", the corrected
// forms of the study's Eqs. 9 and 10), written once as templates so that the
// same expression serves Ceres's jets (the fit) and plain doubles (fitted
// values, residuals, the tests). Units: sigma_c in kPa, f_c a fraction,
// eta_p = q/p at the peak.
#include <array>
#include <cmath>
#include <cstddef>

namespace triax::fit {

// Eq. 9, one fines content: eta_p(sigma_c) = A1 exp(-sigma_c / p1) + eta0.
struct Eq9 {
  static constexpr std::size_t kParameters = 3;
  static constexpr std::array<const char*, kParameters> kNames = {"A1", "p1_kpa", "eta0"};
  enum Index : std::size_t { A1 = 0, p1_kpa = 1, eta0 = 2 };

  // Decay pressure of the exponential (kPa); the model needs it > 0.
  template <typename T>
  static T decay_kpa(const T* q, double /*fines_content*/) {
    return q[p1_kpa];
  }
  template <typename T>
  static T stress_ratio(const T* q, double fines_content, double sigma_kpa) {
    using std::exp;
    return q[A1] * exp(-sigma_kpa / decay_kpa(q, fines_content)) + q[eta0];
  }
};

// Eq. 10, all fines contents at once:
// eta_p(sigma_c, f_c) = A exp(-sigma_c / (a_f f_c + b_f)) + c_f f_c + eta_f.
struct Eq10 {
  static constexpr std::size_t kParameters = 5;
  static constexpr std::array<const char*, kParameters> kNames = {"A", "a_f_kpa", "b_f_kpa", "c_f", "eta_f"};
  enum Index : std::size_t { A = 0, a_f_kpa = 1, b_f_kpa = 2, c_f = 3, eta_f = 4 };

  // The decay pressure a_f f_c + b_f (kPa); the model needs it > 0.
  template <typename T>
  static T decay_kpa(const T* q, double fines_content) {
    return q[a_f_kpa] * fines_content + q[b_f_kpa];
  }
  template <typename T>
  static T stress_ratio(const T* q, double fines_content, double sigma_kpa) {
    using std::exp;
    return q[A] * exp(-sigma_kpa / decay_kpa(q, fines_content)) + q[c_f] * fines_content + q[eta_f];
  }
};

}  // namespace triax::fit
