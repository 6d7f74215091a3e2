#pragma once
// A thin layer over the HDF5 C API for the artifact files: identifiers that
// close themselves, every failure turned into an exception carrying
// HDF5's own reason, and the few typed writes and reads the artifacts need.
// The C API rather than the C++ one because byte-identical files need
// H5Pset_obj_track_times on group creation lists, which the 1.10 C++ API
// lacks (DEPENDENCIES.md). Only lib/io and its tests include this.
#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/input_error.hpp"

namespace triax::io::hdf5 {

// An HDF5 failure; the message names the operation and HDF5's reason.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// Turn HDF5's automatic printing of its error stack off (once per process):
// errors reach the user as exceptions, not as a stack dump on stderr.
void silence_error_printing();

// A negative HDF5 result becomes an Error "what: reason".
hid_t check(hid_t id, const std::string& what);
herr_t check(herr_t status, const std::string& what);

// An identifier that closes itself with the function it was opened for.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(Id&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  Id& operator=(Id&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      close_ = other.close_;
    }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  // Close now, reporting failure (a file's close is where it is flushed).
  void close(const std::string& what);
  void reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*close_)(hid_t) = nullptr;
};

// Creation property lists with modification-time tracking off: with it,
// every object header carries a timestamp and equal content gives unequal
// bytes (DEPENDENCIES.md: file, group AND dataset lists).
Id file_creation_list();
Id group_creation_list();
Id dataset_creation_list();

// Open group `path` below loc, creating it and any missing parents with
// group_creation_list() ("/" or "" is loc itself). HDF5's own
// create-intermediate-groups option would give the parents default,
// time-tracked creation lists.
Id open_or_create_group(hid_t loc, const std::string& path);

// Open artifact `path` read-only. InputError "PATH: no such file", "PATH:
// is a directory, not an HDF5 file" or "PATH: not an HDF5 file" first.
Id open_for_reading(const std::string& path);
// Group `group` ("/", "/states/peak"; a missing leading '/' is added) of
// the open `file` of artifact `path`. InputError "PATH: group G is missing"
// or "PATH: G is not a group".
Id open_group_for_reading(const std::string& path, hid_t file, const std::string& group);

// Whether an object exists at path below loc (every component checked, so
// a missing parent is "no", not an error).
bool exists(hid_t loc, const std::string& path);

// Datasets: little-endian file types, native memory types, a "units"
// attribute. dims may contain zeros (an empty contact list).
void write_doubles(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                   const double* data, const std::string& units);
void write_int64s(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                  const std::int64_t* data, const std::string& units);
void write_int32s(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                  const std::int32_t* data, const std::string& units);
void write_uint8s(hid_t loc, const std::string& name, const std::vector<hsize_t>& dims,
                  const std::uint8_t* data, const std::string& units);

// Attributes, replacing one of the same name. Strings are fixed-length
// (null-padded): variable-length ones live in a global heap whose unused
// bytes HDF5 does not clear, which would break byte reproducibility.
void write_attribute(hid_t obj, const std::string& name, double value);
void write_attribute(hid_t obj, const std::string& name, std::int64_t value);
void write_attribute(hid_t obj, const std::string& name, std::uint64_t value);
void write_attribute(hid_t obj, const std::string& name, const std::string& value);
void write_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& values);

// Reads. The caller checks shapes and types first; these convert to the
// native type (HDF5 converts e.g. float32 or int32 files transparently).
std::vector<hsize_t> dataset_shape(hid_t dataset);
H5T_class_t dataset_class(hid_t dataset);
void read_all(hid_t dataset, hid_t native_type, void* data);
// Scalar attributes; strings may be fixed- or variable-length (h5py
// writes the latter by default).
double read_double_attribute(hid_t obj, const std::string& name);
std::uint64_t read_uint64_attribute(hid_t obj, const std::string& name);
std::string read_string_attribute(hid_t obj, const std::string& name);
// A string array attribute (e.g. "columns", "inputs"), fixed- or
// variable-length, one string per element; a scalar string gives one.
std::vector<std::string> read_string_array_attribute(hid_t obj, const std::string& name);

// Run a read of file `path`: HDF5 failures inside it (a damaged file, an
// unconvertible type) are bad input, an InputError naming the file.
template <typename Action>
auto reading(const std::string& path, Action action) {
  silence_error_printing();
  try {
    return action();
  } catch (const Error& error) {
    throw InputError(path + ": " + error.what());
  }
}

}  // namespace triax::io::hdf5
