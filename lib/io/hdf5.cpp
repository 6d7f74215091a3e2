#include "io/hdf5.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>

namespace triax::io::hdf5 {
namespace {

// The most specific entry of HDF5's error stack (walking upward starts at
// the function where the error arose), then clear the stack.
std::string reason() {
  std::string text;
  auto innermost = [](unsigned n, const H5E_error2_t* error, void* data) -> herr_t {
    if (n == 0 && error->desc != nullptr) *static_cast<std::string*>(data) = error->desc;
    return 0;
  };
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, &text);
  H5Eclear2(H5E_DEFAULT);
  return text.empty() ? "unknown HDF5 error" : text;
}

// The path of an open object, for messages ("/walls/stress").
std::string object_name(hid_t obj) {
  char buffer[512] = "";
  H5Iget_name(obj, buffer, sizeof buffer);
  return buffer;
}

std::string name_of(hid_t loc, const std::string& child) {
  std::string parent = object_name(loc);
  if (parent.empty() || parent.back() != '/') parent += '/';
  return parent + child;
}

std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    if (end > start) parts.push_back(path.substr(start, end - start));
    start = end + 1;
  }
  return parts;
}

Id creation_list(hid_t property_class) {
  Id list(check(H5Pcreate(property_class), "create a property list"), H5Pclose);
  check(H5Pset_obj_track_times(list.get(), false), "turn off time tracking");
  return list;
}

void write_dataset(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                   hid_t file_type, hid_t memory_type, const void* data, const std::string& units) {
  const std::string where = name_of(loc, name);
  Id space(check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr),
                 "create the dataspace of " + where),
           H5Sclose);
  const Id list = dataset_creation_list();
  Id dataset(check(H5Dcreate2(loc, name.c_str(), file_type, space.get(), H5P_DEFAULT, list.get(), H5P_DEFAULT),
                   "create " + where),
             H5Dclose);
  hsize_t count = 1;
  for (const hsize_t d : dims) count *= d;
  // An empty buffer may be null, which H5Dwrite refuses; nothing to write anyway.
  if (count > 0)
    check(H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + where);
  write_attribute(dataset.get(), "units", units);
}

Id string_type(std::size_t size) {
  Id type(check(H5Tcopy(H5T_C_S1), "copy the string type"), H5Tclose);
  check(H5Tset_size(type.get(), std::max<std::size_t>(size, 1)), "size the string type");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "pad the string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set the string character set");
  return type;
}

void write_attribute_data(hid_t obj, const std::string& name, hid_t file_type, hid_t memory_type,
                          hid_t space, const void* data) {
  const std::string where = "attribute " + name + " of " + object_name(obj);
  if (check(H5Aexists(obj, name.c_str()), "look up " + where) > 0)
    check(H5Adelete(obj, name.c_str()), "replace " + where);
  Id attribute(check(H5Acreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT), "create " + where),
               H5Aclose);
  check(H5Awrite(attribute.get(), memory_type, data), "write " + where);
}

void write_scalar(hid_t obj, const std::string& name, hid_t file_type, hid_t memory_type, const void* data) {
  Id space(check(H5Screate(H5S_SCALAR), "create a scalar dataspace"), H5Sclose);
  write_attribute_data(obj, name, file_type, memory_type, space.get(), data);
}

// A single-valued attribute of an allowed type class, opened.
Id open_single(hid_t obj, const std::string& name, std::initializer_list<H5T_class_t> classes, const char* expected) {
  const std::string where = "attribute " + name;
  Id attribute(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open " + where), H5Aclose);
  Id space(check(H5Aget_space(attribute.get()), "read the shape of " + where), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) throw Error(where + " must be a single value");
  Id type(check(H5Aget_type(attribute.get()), "read the type of " + where), H5Tclose);
  const H5T_class_t found = H5Tget_class(type.get());
  if (std::find(classes.begin(), classes.end(), found) == classes.end())
    throw Error(where + " must be " + expected);
  return attribute;
}

}  // namespace

void silence_error_printing() {
  static const bool silenced = (H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr), true);
  (void)silenced;
}

hid_t check(hid_t id, const std::string& what) {
  if (id < 0) throw Error(what + ": " + reason());
  return id;
}

herr_t check(herr_t status, const std::string& what) {
  if (status < 0) throw Error(what + ": " + reason());
  return status;
}

void Id::close(const std::string& what) {
  const herr_t status = valid() ? close_(id_) : 0;
  id_ = H5I_INVALID_HID;
  check(status, what);
}

void Id::reset() {
  if (valid()) close_(id_);
  id_ = H5I_INVALID_HID;
}

Id file_creation_list() { return creation_list(H5P_FILE_CREATE); }
Id group_creation_list() { return creation_list(H5P_GROUP_CREATE); }
Id dataset_creation_list() { return creation_list(H5P_DATASET_CREATE); }

Id open_or_create_group(hid_t loc, const std::string& path) {
  const bool absolute = !path.empty() && path.front() == '/';
  Id group(check(H5Gopen2(loc, absolute ? "/" : ".", H5P_DEFAULT), "open group " + path), H5Gclose);
  const Id list = group_creation_list();
  for (const std::string& part : components(path)) {
    const hid_t parent = group.get();
    const bool present = check(H5Lexists(parent, part.c_str(), H5P_DEFAULT), "look up " + path) > 0;
    const hid_t child = present ? H5Gopen2(parent, part.c_str(), H5P_DEFAULT)
                                : H5Gcreate2(parent, part.c_str(), H5P_DEFAULT, list.get(), H5P_DEFAULT);
    group = Id(check(child, (present ? "open group " : "create group ") + name_of(parent, part)), H5Gclose);
  }
  return group;
}

Id open_for_reading(const std::string& path) {
  const auto refuse = [&](const std::string& what) { throw InputError(path + ": " + what); };
  std::error_code error;
  if (!std::filesystem::exists(path, error)) refuse("no such file");
  if (std::filesystem::is_directory(path, error)) refuse("is a directory, not an HDF5 file");
  if (H5Fis_hdf5(path.c_str()) <= 0) refuse("not an HDF5 file");
  return Id(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot be opened"), H5Fclose);
}

Id open_group_for_reading(const std::string& path, hid_t file, const std::string& group) {
  std::string where = (group.empty() || group.front() != '/') ? "/" + group : group;
  while (where.size() > 1 && where.back() == '/') where.pop_back();
  if (!exists(file, where)) throw InputError(path + ": group " + where + " is missing");
  Id opened(check(H5Oopen(file, where.c_str(), H5P_DEFAULT), "open " + where), H5Oclose);
  if (H5Iget_type(opened.get()) != H5I_GROUP) throw InputError(path + ": " + where + " is not a group");
  return opened;
}

bool exists(hid_t loc, const std::string& path) {
  std::string prefix = (!path.empty() && path.front() == '/') ? "/" : "";
  for (const std::string& part : components(path)) {
    prefix += part;
    if (check(H5Lexists(loc, prefix.c_str(), H5P_DEFAULT), "look up " + prefix) <= 0) return false;
    prefix += '/';
  }
  return true;
}

void write_doubles(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims, const double* data,
                   const std::string& units) {
  write_dataset(loc, name, dims, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, units);
}

void write_int64s(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                  const std::int64_t* data, const std::string& units) {
  write_dataset(loc, name, dims, H5T_STD_I64LE, H5T_NATIVE_INT64, data, units);
}

void write_int32s(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                  const std::int32_t* data, const std::string& units) {
  write_dataset(loc, name, dims, H5T_STD_I32LE, H5T_NATIVE_INT32, data, units);
}

void write_uint8s(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                  const std::uint8_t* data, const std::string& units) {
  write_dataset(loc, name, dims, H5T_STD_U8LE, H5T_NATIVE_UINT8, data, units);
}

void write_attribute(hid_t obj, const std::string& name, double value) {
  write_scalar(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}

void write_attribute(hid_t obj, const std::string& name, std::int64_t value) {
  write_scalar(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}

void write_attribute(hid_t obj, const std::string& name, std::uint64_t value) {
  write_scalar(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
}

void write_attribute(hid_t obj, const std::string& name, const std::string& value) {
  const Id type = string_type(value.size());
  write_scalar(obj, name, type.get(), type.get(), value.c_str());  // c_str: at least one byte
}

void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size());
  std::vector<char> buffer(values.size() * width, '\0');  // the padding, fully initialised
  for (std::size_t k = 0; k < values.size(); ++k) std::memcpy(&buffer[k * width], values[k].data(), values[k].size());
  const Id type = string_type(width);
  const hsize_t count = values.size();
  Id space(check(H5Screate_simple(1, &count, nullptr), "create a dataspace"), H5Sclose);
  const char empty = '\0';
  write_attribute_data(obj, name, type.get(), type.get(), space.get(), buffer.empty() ? &empty : buffer.data());
}

std::vector<hsize_t> dataset_shape(hid_t dataset) {
  Id space(check(H5Dget_space(dataset), "read a dataset's shape"), H5Sclose);
  const int rank = check(H5Sget_simple_extent_ndims(space.get()), "read a dataset's rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr), "read a dataset's shape");
  return dims;
}

H5T_class_t dataset_class(hid_t dataset) {
  Id type(check(H5Dget_type(dataset), "read a dataset's type"), H5Tclose);
  return H5Tget_class(type.get());
}

void read_all(hid_t dataset, hid_t native_type, void* data) {
  Id space(check(H5Dget_space(dataset), "read a dataset's shape"), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) > 0)
    check(H5Dread(dataset, native_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "read a dataset");
}

double read_double_attribute(hid_t obj, const std::string& name) {
  const Id attribute = open_single(obj, name, {H5T_FLOAT, H5T_INTEGER}, "a number");
  double value = 0.0;
  check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), "read attribute " + name);
  return value;
}

std::uint64_t read_uint64_attribute(hid_t obj, const std::string& name) {
  const Id attribute = open_single(obj, name, {H5T_INTEGER}, "an integer");
  std::uint64_t value = 0;
  check(H5Aread(attribute.get(), H5T_NATIVE_UINT64, &value), "read attribute " + name);
  return value;
}

std::string read_string_attribute(hid_t obj, const std::string& name) {
  const Id attribute = open_single(obj, name, {H5T_STRING}, "a string");
  Id type(check(H5Aget_type(attribute.get()), "read the type of attribute " + name), H5Tclose);
  if (check(H5Tis_variable_str(type.get()), "read the type of attribute " + name) > 0) {
    char* text = nullptr;
    check(H5Aread(attribute.get(), type.get(), &text), "read attribute " + name);
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  std::vector<char> buffer(H5Tget_size(type.get()) + 1, '\0');
  check(H5Aread(attribute.get(), type.get(), buffer.data()), "read attribute " + name);
  return std::string(buffer.data());  // up to the first null: null-terminated or null-padded
}

std::vector<std::string> read_string_array_attribute(hid_t obj, const std::string& name) {
  const std::string where = "attribute " + name;
  Id attribute(check(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "open " + where), H5Aclose);
  Id type(check(H5Aget_type(attribute.get()), "read the type of " + where), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) throw Error(where + " must be strings");
  Id space(check(H5Aget_space(attribute.get()), "read the shape of " + where), H5Sclose);
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) throw Error("cannot read the shape of " + where);
  const auto n = static_cast<std::size_t>(count);
  std::vector<std::string> values;
  if (n == 0) return values;
  values.reserve(n);
  if (check(H5Tis_variable_str(type.get()), "read the type of " + where) > 0) {
    std::vector<char*> texts(n, nullptr);
    check(H5Aread(attribute.get(), type.get(), texts.data()), "read " + where);
    for (const char* text : texts) values.emplace_back(text != nullptr ? text : "");
    H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, texts.data());
    return values;
  }
  const std::size_t width = H5Tget_size(type.get());
  std::vector<char> buffer(n * width, '\0');
  check(H5Aread(attribute.get(), type.get(), buffer.data()), "read " + where);
  for (std::size_t k = 0; k < n; ++k) {
    const char* start = buffer.data() + k * width;
    values.emplace_back(start, std::find(start, start + width, '\0'));  // up to the padding, or the full width
  }
  return values;
}

}  // namespace triax::io::hdf5
