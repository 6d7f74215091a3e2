#pragma once
// Numbers read out of any artifact by name, for golden regression
// (`triax check`): the pipeline knows nothing of the layout, only where a
// quantity sits in the file.
#include <string>
#include <vector>

namespace triax::io {

// The numeric values named by `name` in the HDF5 file h5_path:
//   "void_ratio"                 a numeric attribute of the root group;
//   "/consolidation/void_ratio"  every element of a numeric dataset
//                                (row-major);
//   "/eq10@A"                    attribute A of the group or dataset /eq10.
// Attributes may be scalars or arrays (every element). Integers convert to
// double. InputError naming the file and the object when it is absent,
// not numeric, or the file cannot be read.
std::vector<double> read_quantity(const std::string& h5_path, const std::string& name);

}  // namespace triax::io
