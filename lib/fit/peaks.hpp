#pragma once
// The data triax-fit fits: one peak stress ratio per drained triaxial test,
// with the test's fines content and confining pressure. They come from
// shear artifacts (triax-shear's root attributes) or from a CSV of peaks
// (INTERFACES.md, "Fits (fit)"), so that a table from the study or from
// another code can be fitted the same way.
#include <cstddef>
#include <string>
#include <vector>

namespace triax::fit {

struct Peak {
  double fines_content = 0.0;           // fraction of the solid volume, [0, 1)
  double confining_pressure_kpa = 0.0;  // sigma_c, (0, inf)
  double peak_stress_ratio = 0.0;       // eta_p = q/p at the peak, (0, 3)
  std::size_t input = 0;                // which input (the --in index) it came from
  // For messages and for the reasons fit.h5 keeps: "--in[2]" or
  // "--in[0] line 12" -- the input's place, not its path, so that the
  // artifact does not depend on where the inputs were (a store, a host).
  std::string source;
};

// The peaks of one input: an HDF5 shear artifact (told apart by the HDF5
// signature at offset 0, not by the name) gives one, a CSV any number.
// Every error is an InputError naming the file (and the line and column,
// or the attribute) and the allowed range.
std::vector<Peak> read_peaks(const std::string& path, std::size_t input);

// A header line naming the columns fines_content, confining_pressure_kpa
// and peak_stress_ratio (any order; other columns are ignored), then one
// test per line; blank lines are skipped. At least one row.
std::vector<Peak> read_peaks_csv(const std::string& path, std::size_t input);

// A triax-shear artifact: root attributes stage ("shear"),
// peak_stress_ratio, confining_pressure (Pa) and fines_content.
Peak read_shear_peak(const std::string& path, std::size_t input);

// "--in[2]": how Peak::source names an input.
std::string input_label(std::size_t input);

// Whether the file starts with the HDF5 signature "\x89HDF\r\n\x1a\n".
bool is_hdf5_file(const std::string& path);

}  // namespace triax::fit
