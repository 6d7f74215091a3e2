#pragma once
// A checker of XDMF (version 2) files for the tests, so that "it opens in
// ParaView" is tested rather than assumed. It parses the file as XML (a
// small well-formedness parser: elements, attributes, text, comments,
// processing instructions, a DOCTYPE, CDATA, the predefined and numeric
// entities; tags must match, one root, nothing after it), then checks
//   - every DataItem with Format="HDF": "file.h5:/path" names (relative to
//     the XDMF file's folder) an existing dataset whose shape equals
//     Dimensions and whose type matches NumberType/Precision (defaults
//     Float/4, as XDMF's); every DataItem with Format="XML" (the default)
//     holds as many numbers as Dimensions multiply to;
//   - every Uniform grid: an XYZ Geometry of [N,3] points; its Topology's
//     NumberOfElements (and NodesPerElement) agree with the connectivity's
//     shape, every connectivity index lies in [0, N) (the dataset is read);
//     a Polyvertex without connectivity has at most N elements; every
//     Attribute has one row per node (Center="Node", the default) or per
//     element (Center="Cell") and 1 (Scalar), 3 (Vector) or 9 (Tensor)
//     components.
// Anything it cannot verify (another Format, GeometryType or ItemType) is a
// problem too: a test passes only on what was checked.
//
// Linked into test executables as the library triax_xdmf_check
// (tests/CMakeLists.txt).
#include <filesystem>
#include <string>
#include <vector>

namespace triax::io::testing {

// Every problem found, each naming the XDMF file, the line and the element;
// empty when the file is fine. An unreadable file is one problem.
std::vector<std::string> xdmf_problems(const std::filesystem::path& xdmf);

// The problems as one text, one per line (for a test's failure message).
std::string xdmf_problem_text(const std::vector<std::string>& problems);

}  // namespace triax::io::testing
