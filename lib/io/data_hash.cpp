#include "io/data_hash.hpp"

#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <vector>

#include "core/input_error.hpp"
#include "core/hash.hpp"
#include "io/hdf5.hpp"

namespace triax::io {
namespace {

using hdf5::check;
using hdf5::Id;

// The attribute that names the commit (ArtifactWriter): it does not change
// results, and two commits that compute the same bits must hash equal.
constexpr const char* kCommitAttribute = "program_version";

class Hasher {
 public:
  void bytes(const void* data, std::size_t size) { state_.add(data, size); }
  // Length first, so that ("ab", "c") and ("a", "bc") differ.
  void text(const char* s) {
    const std::uint64_t n = s == nullptr ? UINT64_MAX : std::strlen(s);
    bytes(&n, sizeof n);
    if (s != nullptr) bytes(s, n);
  }
  void number(std::uint64_t v) { bytes(&v, sizeof v); }
  std::string digest() const { return core::hex(state_.value()); }

 private:
  core::StreamHash state_;
};

// Shape, type class and values of a dataset or attribute. Values are read
// in the native form of the stored type, so the hash says what the numbers
// are, not how the file lays them out (chunks, byte order).
template <typename Read>
void hash_values(Hasher& h, hid_t stored_type, hid_t space, Read read) {
  const int rank = check(H5Sget_simple_extent_ndims(space), "read a rank");
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), "read a shape");
  h.number(static_cast<std::uint64_t>(rank));
  for (const hsize_t d : dims) h.number(d);
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  if (points < 0) throw hdf5::Error("count elements: not a simple dataspace");
  const auto count = static_cast<std::size_t>(points);
  const H5T_class_t type_class = H5Tget_class(stored_type);
  h.number(static_cast<std::uint64_t>(type_class));
  if (type_class == H5T_STRING && H5Tis_variable_str(stored_type) > 0) {
    const Id memory(check(H5Tcopy(H5T_C_S1), "copy a string type"), H5Tclose);
    check(H5Tset_size(memory.get(), H5T_VARIABLE), "size a string type");
    std::vector<char*> strings(count, nullptr);
    check(read(memory.get(), strings.data()), "read strings");
    for (char* s : strings) h.text(s);
    H5Dvlen_reclaim(memory.get(), space, H5P_DEFAULT, strings.data());
    return;
  }
  const Id native(check(H5Tget_native_type(stored_type, H5T_DIR_ASCEND), "find a native type"), H5Tclose);
  const std::size_t size = H5Tget_size(native.get());
  h.number(size);
  std::vector<unsigned char> buffer(count * size);
  if (!buffer.empty()) check(read(native.get(), buffer.data()), "read values");
  h.bytes(buffer.data(), buffer.size());
}

struct Walk {
  Hasher& hasher;
  std::string path;                    // of the object whose members are visited
  std::exception_ptr error = nullptr;  // an exception must not cross HDF5's C frames
};

// Run a callback's body, keeping its exception for after the iteration.
template <typename Body>
herr_t guarded(Walk& walk, Body body) {
  try {
    body();
    return 0;
  } catch (...) {
    walk.error = std::current_exception();
    return -1;
  }
}

void rethrow(const Walk& walk) {
  if (walk.error) std::rethrow_exception(walk.error);
}

herr_t hash_attribute(hid_t object, const char* name, const H5A_info_t*, void* data) {
  Walk& walk = *static_cast<Walk*>(data);
  return guarded(walk, [&] {
    if (walk.path == "/" && std::strcmp(name, kCommitAttribute) == 0) return;
    walk.hasher.text("attribute");
    walk.hasher.text(name);
    const Id attribute(check(H5Aopen(object, name, H5P_DEFAULT), std::string("open attribute ") + name), H5Aclose);
    const Id type(check(H5Aget_type(attribute.get()), "read an attribute type"), H5Tclose);
    const Id space(check(H5Aget_space(attribute.get()), "read an attribute shape"), H5Sclose);
    hash_values(walk.hasher, type.get(), space.get(),
                [&](hid_t memory, void* buffer) { return H5Aread(attribute.get(), memory, buffer); });
  });
}

void hash_attributes(Hasher& h, hid_t object, const std::string& path) {
  Walk walk{h, path};
  hsize_t index = 0;
  const herr_t status = H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_INC, &index, hash_attribute, &walk);
  rethrow(walk);
  check(status, "list the attributes of " + path);
}

void hash_group(Hasher& h, hid_t group, const std::string& path);

herr_t hash_member(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  Walk& walk = *static_cast<Walk*>(data);
  return guarded(walk, [&] {
    const std::string path = (walk.path == "/" ? std::string("/") : walk.path + "/") + name;
    walk.hasher.text(path.c_str());
    if (info->type != H5L_TYPE_HARD) {  // a soft or external link: its name is what it says
      walk.hasher.text("link");
      return;
    }
    const Id object(check(H5Oopen(group, name, H5P_DEFAULT), "open " + path), H5Oclose);
    switch (H5Iget_type(object.get())) {
      case H5I_GROUP:
        walk.hasher.text("group");
        hash_group(walk.hasher, object.get(), path);
        break;
      case H5I_DATASET: {
        walk.hasher.text("dataset");
        hash_attributes(walk.hasher, object.get(), path);
        const Id type(check(H5Dget_type(object.get()), "read the type of " + path), H5Tclose);
        const Id space(check(H5Dget_space(object.get()), "read the shape of " + path), H5Sclose);
        hash_values(walk.hasher, type.get(), space.get(), [&](hid_t memory, void* buffer) {
          return H5Dread(object.get(), memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
        });
        break;
      }
      default:
        walk.hasher.text("other");  // a named datatype: not written by triax
    }
  });
}

void hash_group(Hasher& h, hid_t group, const std::string& path) {
  hash_attributes(h, group, path);
  Walk walk{h, path};
  hsize_t index = 0;
  const herr_t status = H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, &index, hash_member, &walk);
  rethrow(walk);
  check(status, "list the members of " + path);
}

}  // namespace

std::string data_hash(const std::string& path) {
  hdf5::silence_error_printing();
  // Not HDF5 (or unreadable): the bytes, with core::file_hash's errors.
  if (H5Fis_hdf5(path.c_str()) <= 0) return core::file_hash(path);
  return hdf5::reading(path, [&] {
    const Id file(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "open " + path), H5Fclose);
    Hasher h;
    h.text("triax data hash 1");
    hash_group(h, file.get(), "/");
    return h.digest();
  });
}

}  // namespace triax::io
