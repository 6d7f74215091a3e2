#pragma once
// Peaks grouped by fines content for Eq. 9. A specimen's measured fines
// content differs slightly from its nominal one (0.1987 for 0.2: whole
// particles), so equal is "within a tolerance" (fit.fines_content_tolerance).
#include <cstddef>
#include <vector>

#include "fit/peaks.hpp"

namespace triax::fit {

struct FinesGroup {
  double fines_content = 0.0;        // the mean over the group's peaks
  std::vector<std::size_t> members;  // indices into the peaks, ascending
};

// The order triax-fit works in: ascending fines content, then confining
// pressure, ties in input order (a stable sort: the same inputs give the
// same order).
std::vector<Peak> sorted_peaks(std::vector<Peak> peaks);

// Groups of sorted peaks: going up in fines content, a peak joins the
// current group while it lies within `tolerance` of the group's first
// (smallest) fines content, else it starts the next group. So every two
// members differ by at most the tolerance, whatever the spacing.
std::vector<FinesGroup> group_by_fines_content(const std::vector<Peak>& sorted, double tolerance);

}  // namespace triax::fit
