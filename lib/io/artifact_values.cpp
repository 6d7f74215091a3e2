#include "io/artifact_values.hpp"

#include <filesystem>

#include "core/input_error.hpp"
#include "io/hdf5.hpp"

namespace triax::io {
namespace {

using hdf5::check;

[[noreturn]] void refuse(const std::string& path, const std::string& name, const std::string& what) {
  throw InputError(path + ": quantity " + name + ": " + what);
}

bool numeric(H5T_class_t kind) { return kind == H5T_FLOAT || kind == H5T_INTEGER; }

const char* describe(H5T_class_t kind) {
  switch (kind) {
    case H5T_STRING: return "strings";
    case H5T_COMPOUND: return "compound records";
    case H5T_ENUM: return "enumerations";
    default: return "not numbers";
  }
}

std::vector<double> read_attribute(const std::string& path, const std::string& name, hid_t object,
                                   const std::string& object_path, const std::string& attribute) {
  const std::string where = "attribute " + attribute + " of " + object_path;
  if (check(H5Aexists(object, attribute.c_str()), "look up " + where) <= 0) refuse(path, name, where + " is missing");
  const hdf5::Id a(check(H5Aopen(object, attribute.c_str(), H5P_DEFAULT), "open " + where), H5Aclose);
  const hdf5::Id type(check(H5Aget_type(a.get()), "read the type of " + where), H5Tclose);
  const H5T_class_t kind = H5Tget_class(type.get());
  if (!numeric(kind)) refuse(path, name, where + " holds " + describe(kind) + ", not numbers");
  const hdf5::Id space(check(H5Aget_space(a.get()), "read the shape of " + where), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) throw hdf5::Error("cannot read the shape of " + where);
  std::vector<double> values(static_cast<std::size_t>(count));
  if (!values.empty()) check(H5Aread(a.get(), H5T_NATIVE_DOUBLE, values.data()), "read " + where);
  return values;
}

std::vector<double> read_dataset(const std::string& path, const std::string& name, hid_t file,
                                 const std::string& dataset_path) {
  const hdf5::Id object(check(H5Oopen(file, dataset_path.c_str(), H5P_DEFAULT), "open " + dataset_path), H5Oclose);
  if (H5Iget_type(object.get()) != H5I_DATASET) refuse(path, name, dataset_path + " is a group, not a dataset");
  const H5T_class_t kind = hdf5::dataset_class(object.get());
  if (!numeric(kind)) refuse(path, name, dataset_path + " holds " + describe(kind) + ", not numbers");
  std::size_t count = 1;
  for (const hsize_t d : hdf5::dataset_shape(object.get())) count *= static_cast<std::size_t>(d);
  std::vector<double> values(count);
  hdf5::read_all(object.get(), H5T_NATIVE_DOUBLE, values.data());
  return values;
}

}  // namespace

std::vector<double> read_quantity(const std::string& h5_path, const std::string& name) {
  if (name.empty()) refuse(h5_path, "''", "an empty name (expected NAME, /PATH or /PATH@ATTRIBUTE)");
  std::error_code error;
  if (!std::filesystem::is_regular_file(h5_path, error)) throw InputError(h5_path + ": no such file");
  return hdf5::reading(h5_path, [&] {
    if (H5Fis_hdf5(h5_path.c_str()) <= 0) throw InputError(h5_path + ": not an HDF5 file");
    const hdf5::Id file(check(H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot be opened"), H5Fclose);
    if (name.front() != '/') {
      const hdf5::Id root(check(H5Oopen(file.get(), "/", H5P_DEFAULT), "open /"), H5Oclose);
      return read_attribute(h5_path, name, root.get(), "/", name);
    }
    const std::size_t at = name.find('@');
    const std::string object_path = name.substr(0, at);
    if (!hdf5::exists(file.get(), object_path)) refuse(h5_path, name, object_path + " is missing");
    if (at == std::string::npos) return read_dataset(h5_path, name, file.get(), object_path);
    const std::string attribute = name.substr(at + 1);
    if (attribute.empty()) refuse(h5_path, name, "no attribute name after '@'");
    const hdf5::Id object(check(H5Oopen(file.get(), object_path.c_str(), H5P_DEFAULT), "open " + object_path),
                          H5Oclose);
    return read_attribute(h5_path, name, object.get(), object_path, attribute);
  });
}

}  // namespace triax::io
