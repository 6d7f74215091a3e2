#pragma once
// The XDMF view of a specimen state written with the state_file.hpp layout
// (what triax-pack, triax-consolidate and triax-shear put beside their
// artifacts as OUT.xdmf), two grids per state group G:
//   "<name>"           the particles: a point cloud with radius, fraction
//                      and velocity (vector);
//   "<name> contacts"  the stored contacts G/contacts/pairs (int64 [M,2]) as
//                      line segments with shear_force (vector, N) per
//                      segment; left out when M = 0 (xdmf.hpp).
// A state stores overlaps, not normal forces (they follow from the
// geometry and the stiffness): triax-micro's XDMF has those, per contact.
// Header only: it only names datasets the state layout already has.
#include <string>
#include <vector>

#include "dem/system.hpp"
#include "io/xdmf.hpp"

namespace triax::io {

inline std::vector<XdmfGrid> state_xdmf_grids(const std::string& name, const std::string& group,
                                              const dem::SystemState& state) {
  const std::uint64_t n = state.particles.size(), m = state.history_pairs.size();
  using N = XdmfNumber;
  return {{name,
           group,
           n,
           std::nullopt,
           {{"radius", "particles/radius", N::float64, 1},
            {"fraction", "particles/fraction", N::uint8, 1},
            {"id", "particles/id", N::int64, 1},
            {"velocity", "particles/velocity", N::float64, 3}}},
          {name + " contacts", group, n, XdmfSegments{"contacts/pairs", N::int64, m},
           {{"shear_force", "contacts/shear_force", N::float64, 3}}}};
}

}  // namespace triax::io
