#pragma once
// A study held in memory (no files): consolidations and shear tests with
// known numbers, for the report's figure and table tests.
#include <cmath>
#include <string>
#include <vector>

#include "report/study_inputs.hpp"

namespace triax::report::testing {

inline NamedTable table(std::vector<std::string> columns, std::vector<std::vector<double>> rows) {
  core::Table t;
  t.columns = columns;
  t.units.assign(columns.size(), "1");
  t.rows = std::move(rows);
  return {t, "synthetic"};
}

// Peak stress ratio of the synthetic tests: Eq. 9-like in sigma (kPa).
inline double synthetic_peak(double fines, double sigma_kpa) {
  return -0.3 * std::exp(-sigma_kpa / (250 - 500 * fines)) + 1.2 + fines;
}

// fines x pressures_kpa shear tests, one consolidation per fines content
// (at every pressure), inputs numbered in that order.
inline StudyInputs synthetic_study(const std::vector<double>& fines, const std::vector<double>& pressures_kpa) {
  StudyInputs s;
  std::size_t input = 0;
  for (double f : fines) {
    ConsolidationRun c;
    c.input = input++;
    c.fines_content = f;
    c.coarse = 100;
    c.fine = f > 0 ? 400 : 0;
    std::vector<std::vector<double>> rows;
    for (double p : pressures_kpa)
      rows.push_back({p * 1e3, 0.7 - 0.5 * f - 0.01 * std::log10(p), 0.9 - 0.1 * f - 0.02 * std::log10(p), 4.5,
                      f > 0 ? 0.9 - f : std::nan("")});
    c.path = table({"pressure", "void_ratio", "skeleton_void_ratio", "coordination_number", "rattler_fraction_fines"},
                   rows);
    s.consolidations.push_back(c);
    s.files.push_back({c.input, "consolidate.h5", "triax-consolidate", "v1", "00c0"});
  }
  for (double f : fines)
    for (double p : pressures_kpa) {
      ShearRun r;
      r.input = input++;
      r.fines_content = f;
      r.confining_pressure = p * 1e3;
      r.peak_stress_ratio = synthetic_peak(f, p);
      r.peak_axial_strain = 0.02;
      std::vector<std::vector<double>> rows;
      for (int i = 0; i <= 10; ++i) {
        const double e = 0.005 * i, eta = r.peak_stress_ratio * (i <= 4 ? i / 4.0 : 1 - 0.02 * (i - 4));
        // p rises with q in a drained test (dp = dq / 3); the contacts' a little below the walls'.
        const double q = eta * p * 1e3 / (1 - eta / 3), mean = p * 1e3 + q / 3;
        // The von Mises forms a little above the axial ones (they need not sum to the total).
        rows.push_back({e, eta, -0.1 * e, eta, 0.8 * eta, 0.15 * eta, 0.01 * eta, 0.04 * eta, q, mean, 0.99 * q,
                        0.99 * mean, 0.82 * eta, 0.16 * eta, 0.02 * eta});
      }
      r.history = table({"axial_strain", "stress_ratio", "volumetric_strain", "stress_ratio_contacts",
                         "stress_ratio_cc", "stress_ratio_cf", "stress_ratio_ff", "stress_ratio_walls", "q", "p",
                         "q_contacts", "p_contacts", "stress_ratio_cc_von_mises", "stress_ratio_cf_von_mises",
                         "stress_ratio_ff_von_mises"},
                        rows);
      s.shears.push_back(r);
      s.files.push_back({r.input, "shear.h5", "triax-shear", "v1", "5ea5"});
    }
  return s;
}

}  // namespace triax::report::testing
