#pragma once
// XDMF (version 2) descriptions of grids whose data are datasets of an
// HDF5 artifact, so that ParaView opens the artifact directly. Every grid
// stands on the particle centres of one HDF5 group (G/particles/position,
// float64 [N,3]) and is one of two kinds:
//   - a point cloud: a Polyvertex of the N centres, attributes per particle
//     (Center="Node"): apply a Glyph filter scaled by radius to see spheres;
//   - line segments: a Polyline of M two-node elements whose connectivity
//     is a [M,2] dataset of particle indices (contacts: force chains),
//     attributes per segment (Center="Cell"): apply a Tube filter, or colour
//     the lines by an attribute.
// A grid of line segments with M = 0 is left out of the file: an XDMF
// DataItem of zero size is refused by ParaView's readers, and a state
// without contacts has nothing to draw. The XDMF file names the HDF5 file
// relative to itself, so keep both in one folder.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace triax::io {

// The stored number type of a dataset (NumberType and Precision in XDMF).
enum class XdmfNumber { float64, int64, int32, uint8 };

struct XdmfAttribute {
  std::string name;     // as ParaView shows it
  std::string dataset;  // below the grid's group, e.g. "particles/coordination"
  XdmfNumber type = XdmfNumber::float64;
  int components = 1;   // 1 scalar, 3 vector
};

// The connectivity of a grid of line segments.
struct XdmfSegments {
  std::string dataset;  // below the grid's group: [count, 2] particle indices
  XdmfNumber type = XdmfNumber::int64;
  std::uint64_t count = 0;
};

struct XdmfGrid {
  std::string name;   // e.g. "0/peak" or "0/peak force chains"
  std::string group;  // the HDF5 group holding particles/position [points,3]
  std::uint64_t points = 0;
  std::optional<XdmfSegments> segments;   // absent: a point cloud
  std::vector<XdmfAttribute> attributes;  // per point, or per segment
};

// The XDMF text of the grids of h5_file (a path relative to the XDMF file:
// usually the artifact's file name), one spatial collection, in order.
std::string xdmf_collection(const std::string& h5_file, const std::vector<XdmfGrid>& grids);

// Writes xdmf_collection(the artifact's file name, grids) to OUT.xdmf
// beside the artifact OUT (text_file.hpp's sibling_path), atomically.
void write_xdmf_beside(const std::string& out, const std::vector<XdmfGrid>& grids);

}  // namespace triax::io
