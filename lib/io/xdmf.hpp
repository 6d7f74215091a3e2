#pragma once
// XDMF (version 2) descriptions of particle states stored in an HDF5
// artifact, so that ParaView opens them directly: each state is a
// Polyvertex grid of the particle centres carrying per-particle
// attributes (apply a Glyph filter scaled by radius to see spheres). The
// XDMF file points into the HDF5 file by its name, so keep both together.
#include <cstdint>
#include <string>
#include <vector>

namespace triax::io {

struct XdmfAttribute {
  std::string name;     // as ParaView shows it
  std::string dataset;  // below the grid's group, e.g. "particles/coordination"
  enum class Type { float64, int32, uint8 } type = Type::float64;
  int components = 1;   // 1 scalar, 3 vector
};

struct XdmfGrid {
  std::string name;   // e.g. "0/peak"
  std::string group;  // the HDF5 group holding particles/position [N,3]
  std::uint64_t points = 0;
  std::vector<XdmfAttribute> attributes;
};

// The XDMF text for the grids of h5_file (a path relative to the XDMF
// file: usually the artifact's file name).
std::string xdmf_point_clouds(const std::string& h5_file, const std::vector<XdmfGrid>& grids);

}  // namespace triax::io
