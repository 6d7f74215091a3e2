#pragma once
// The hash of what a file says, not of how it was written down: for a triax
// artifact (HDF5), every group, dataset and attribute in name order, their
// shapes, types and values, leaving out the one attribute that names the
// commit that wrote it (root "program_version"); for any other file (a CSV
// of spheres or peaks), its bytes. Two runs of the same inputs on other
// machines or commits hash equal exactly when their data are bit for bit
// equal (INTERFACES.md, "Golden checks"), which a hash of the file's bytes
// cannot show: the commit id is in them.
#include <string>

namespace triax::io {

// 16 hex digits (XXH3 64). InputError naming the file if it cannot be read.
std::string data_hash(const std::string& path);

}  // namespace triax::io
