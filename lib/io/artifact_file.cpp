#include "io/artifact_file.hpp"

#include <unistd.h>

#include <filesystem>
#include <set>
#include <type_traits>

#include "core/input_error.hpp"
#include "io/hdf5.hpp"

namespace triax::io {
namespace {

namespace fs = std::filesystem;
using hdf5::check;
using hdf5::reading;

static_assert(std::is_same_v<hid_t, std::int64_t>, "ArtifactWriter keeps a hid_t as std::int64_t");

// Run an HDF5 action on file `path`: its failures become runtime errors
// that name the file (the user knows files, not HDF5 identifiers).
template <typename Action>
auto on_file(const std::string& path, Action action) {
  try {
    return action();
  } catch (const hdf5::Error& error) {
    throw std::runtime_error(path + ": " + error.what());
  }
}

}  // namespace

ArtifactWriter::ArtifactWriter(const std::string& path, const Provenance& provenance)
    : path_(path), temp_path_(path + ".tmp-" + std::to_string(::getpid())) {
  hdf5::silence_error_printing();
  on_file(path_, [&] {
    const hdf5::Id creation = hdf5::file_creation_list();
    const hdf5::Id access(check(H5Pcreate(H5P_FILE_ACCESS), "create a property list"), H5Pclose);
    // STRONG: closing the file closes whatever is still open in it, so
    // commit() really has flushed everything when it renames.
    check(H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG), "set the close degree");
    file_ = check(H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, creation.get(), access.get()),
                  "create " + temp_path_);
    try {
      hdf5::write_attribute(file_, "program", provenance.program);
      hdf5::write_attribute(file_, "program_version", provenance.program_version);
      hdf5::write_attribute(file_, "parameters", provenance.parameters_yaml);
      hdf5::write_attribute(file_, "inputs", provenance.input_hashes);
    } catch (...) {
      H5Fclose(file_);
      std::error_code ignored;
      fs::remove(temp_path_, ignored);
      throw;
    }
  });
}

ArtifactWriter::~ArtifactWriter() {
  if (file_ >= 0) H5Fclose(file_);
  std::error_code ignored;
  fs::remove(temp_path_, ignored);  // nothing left after a successful commit
}

std::int64_t ArtifactWriter::file() const {
  if (file_ < 0) throw std::logic_error(path_ + ": written to after commit()");
  return file_;
}

void ArtifactWriter::write_with(const std::function<void(std::int64_t file)>& body) {
  const hid_t id = file();
  on_file(path_, [&] { body(id); });
}

void ArtifactWriter::write_table(const std::string& path, const std::vector<std::string>& columns,
                                 const std::vector<std::vector<double>>& rows, const std::vector<std::string>& units) {
  const auto refuse = [&](const std::string& what) {
    throw std::invalid_argument(path_ + ": cannot write table " + path + ": " + what);
  };
  if (units.size() != columns.size()) refuse("one unit per column is needed");
  std::set<std::string> seen;
  for (const std::string& c : columns)
    if (c.empty() || c.find('/') != std::string::npos || c == "." || !seen.insert(c).second)
      refuse("column name '" + c + "' is empty, contains '/' or repeats");
  for (std::size_t r = 0; r < rows.size(); ++r)
    if (rows[r].size() != columns.size())
      refuse("row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) + " values for " +
             std::to_string(columns.size()) + " columns");
  on_file(path_, [&] {
    const hdf5::Id table = hdf5::open_or_create_group(file(), path);
    hdf5::write_attribute(table.get(), "columns", columns);
    std::vector<double> column(rows.size());
    for (std::size_t c = 0; c < columns.size(); ++c) {
      for (std::size_t r = 0; r < rows.size(); ++r) column[r] = rows[r][c];
      hdf5::write_doubles(table.get(), columns[c], {rows.size()}, column.data(), units[c]);
    }
  });
}

namespace {

// The dataset's parent group (created) and its own name.
std::pair<std::string, std::string> split_dataset_path(const std::string& writer_path, const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (name.empty()) throw std::invalid_argument(writer_path + ": dataset path '" + path + "' has no name");
  return {slash == std::string::npos ? std::string("/") : path.substr(0, slash), name};
}

std::uint64_t element_count(const std::vector<std::uint64_t>& dims) {
  std::uint64_t n = 1;
  for (const std::uint64_t d : dims) n *= d;
  return n;
}

template <typename T, typename Write>
void write_dataset(const std::string& writer_path, hid_t file, const std::string& path,
                   const std::vector<std::uint64_t>& dims, const std::vector<T>& data, Write write) {
  if (element_count(dims) != data.size())
    throw std::invalid_argument(writer_path + ": dataset " + path + ": shape and data size differ");
  const auto [parent, name] = split_dataset_path(writer_path, path);
  on_file(writer_path, [&] {
    const hdf5::Id group = hdf5::open_or_create_group(file, parent);
    const std::vector<hsize_t> shape(dims.begin(), dims.end());
    write(group.get(), name, shape, data.data());
  });
}

}  // namespace

void ArtifactWriter::write_doubles(const std::string& path, const std::vector<std::uint64_t>& dims,
                                   const std::vector<double>& data, const std::string& units) {
  write_dataset(path_, file(), path, dims, data, [&](hid_t g, const std::string& n, const auto& shape, const double* d) {
    hdf5::write_doubles(g, n, shape, d, units);
  });
}

void ArtifactWriter::write_int32s(const std::string& path, const std::vector<std::uint64_t>& dims,
                                  const std::vector<std::int32_t>& data, const std::string& units) {
  write_dataset(path_, file(), path, dims, data,
                [&](hid_t g, const std::string& n, const auto& shape, const std::int32_t* d) {
                  hdf5::write_int32s(g, n, shape, d, units);
                });
}

void ArtifactWriter::write_int64s(const std::string& path, const std::vector<std::uint64_t>& dims,
                                  const std::vector<std::int64_t>& data, const std::string& units) {
  write_dataset(path_, file(), path, dims, data,
                [&](hid_t g, const std::string& n, const auto& shape, const std::int64_t* d) {
                  hdf5::write_int64s(g, n, shape, d, units);
                });
}

void ArtifactWriter::write_uint8s(const std::string& path, const std::vector<std::uint64_t>& dims,
                                  const std::vector<std::uint8_t>& data, const std::string& units) {
  write_dataset(path_, file(), path, dims, data,
                [&](hid_t g, const std::string& n, const auto& shape, const std::uint8_t* d) {
                  hdf5::write_uint8s(g, n, shape, d, units);
                });
}

void ArtifactWriter::create_group(const std::string& path) {
  on_file(path_, [&] { (void)hdf5::open_or_create_group(file(), path); });
}

namespace {

template <typename T>
void set_attribute_on(const std::string& file_path, hid_t file, const std::string& object_path,
                      const std::string& name, const T& value) {
  on_file(file_path, [&] {
    const hdf5::Id object(check(H5Oopen(file, object_path.c_str(), H5P_DEFAULT), "open " + object_path), H5Oclose);
    hdf5::write_attribute(object.get(), name, value);
  });
}

}  // namespace

void ArtifactWriter::set_attribute(const std::string& object_path, const std::string& name, double value) {
  set_attribute_on(path_, file(), object_path, name, value);
}

void ArtifactWriter::set_attribute(const std::string& object_path, const std::string& name, std::int64_t value) {
  set_attribute_on(path_, file(), object_path, name, value);
}

void ArtifactWriter::set_attribute(const std::string& object_path, const std::string& name,
                                   const std::string& value) {
  set_attribute_on(path_, file(), object_path, name, value);
}

void ArtifactWriter::set_attribute(const std::string& object_path, const std::string& name,
                                   const std::vector<std::string>& values) {
  set_attribute_on(path_, file(), object_path, name, values);
}

void ArtifactWriter::commit() {
  const hid_t id = file();
  file_ = -1;
  on_file(path_, [&] { check(H5Fclose(id), "close (flush) " + temp_path_); });
  std::error_code error;
  fs::rename(temp_path_, path_, error);
  if (error) throw std::runtime_error(path_ + ": cannot move " + temp_path_ + " into place: " + error.message());
}

// ---- reading ---------------------------------------------------------------

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

bool has_attribute(hid_t object, const std::string& name) {
  return check(H5Aexists(object, name.c_str()), "look up attribute " + name) > 0;
}

std::string required_string(const std::string& path, hid_t object, const std::string& name, const char* kind) {
  if (!has_attribute(object, name)) refuse(path, "attribute " + name + " of / is missing: not a triax " + kind);
  return hdf5::read_string_attribute(object, name);
}

// One column of a table: a 1-D numeric dataset, converted to double
// (float64 files read back bit for bit).
std::vector<double> read_column(const std::string& path, hid_t table, const std::string& where,
                                const std::string& column, std::string& units) {
  const std::string at = where + "/" + column;
  if (!hdf5::exists(table, column)) refuse(path, at + " is missing (listed in the columns attribute)");
  const hdf5::Id dataset(check(H5Oopen(table, column.c_str(), H5P_DEFAULT), "open " + at), H5Oclose);
  if (H5Iget_type(dataset.get()) != H5I_DATASET) refuse(path, at + " is not a dataset");
  const H5T_class_t kind = hdf5::dataset_class(dataset.get());
  if (kind != H5T_FLOAT && kind != H5T_INTEGER) refuse(path, at + " must hold numbers");
  const std::vector<hsize_t> shape = hdf5::dataset_shape(dataset.get());
  if (shape.size() != 1) refuse(path, at + " must be one-dimensional [rows]");
  std::vector<double> values(shape[0]);
  hdf5::read_all(dataset.get(), H5T_NATIVE_DOUBLE, values.data());
  // Scripts may leave units out; triax always writes them.
  units = has_attribute(dataset.get(), "units") ? hdf5::read_string_attribute(dataset.get(), "units") : "";
  return values;
}

}  // namespace

Provenance read_provenance(const std::string& path) {
  return reading(path, [&] {
    const hdf5::Id file = hdf5::open_for_reading(path);
    Provenance provenance;
    provenance.program = required_string(path, file.get(), "program", "artifact");
    provenance.program_version = required_string(path, file.get(), "program_version", "artifact");
    provenance.parameters_yaml = required_string(path, file.get(), "parameters", "artifact");
    if (!has_attribute(file.get(), "inputs")) refuse(path, "attribute inputs of / is missing: not a triax artifact");
    provenance.input_hashes = hdf5::read_string_array_attribute(file.get(), "inputs");
    return provenance;
  });
}

core::Table read_table(const std::string& path, const std::string& group) {
  return reading(path, [&] {
    const hdf5::Id file = hdf5::open_for_reading(path);
    if (!hdf5::exists(file.get(), group)) refuse(path, "group " + group + " is missing");
    const hdf5::Id table(check(H5Oopen(file.get(), group.c_str(), H5P_DEFAULT), "open " + group), H5Oclose);
    if (H5Iget_type(table.get()) != H5I_GROUP) refuse(path, group + " is not a group");
    if (!has_attribute(table.get(), "columns"))
      refuse(path, "attribute columns of " + group + " is missing: not a table");

    core::Table result;
    result.columns = hdf5::read_string_array_attribute(table.get(), "columns");
    std::vector<std::vector<double>> columns;
    for (const std::string& column : result.columns) {
      std::string units;
      columns.push_back(read_column(path, table.get(), group, column, units));
      result.units.push_back(units);
      if (columns.back().size() != columns.front().size())
        refuse(path, group + "/" + column + " has " + std::to_string(columns.back().size()) + " rows, " + group +
                         "/" + result.columns.front() + " has " + std::to_string(columns.front().size()));
    }
    const std::size_t rows = columns.empty() ? 0 : columns.front().size();
    result.rows.assign(rows, std::vector<double>(columns.size()));
    for (std::size_t c = 0; c < columns.size(); ++c)
      for (std::size_t r = 0; r < rows; ++r) result.rows[r][c] = columns[c][r];
    return result;
  });
}

bool has_attribute(const std::string& path, const std::string& group, const std::string& name) {
  return reading(path, [&] {
    const hdf5::Id file = hdf5::open_for_reading(path);
    const hdf5::Id g = hdf5::open_group_for_reading(path, file.get(), group);
    return check(H5Aexists(g.get(), name.c_str()), "look up attribute " + name) > 0;
  });
}

namespace {

// The attribute `name` of `group`, read by `read`, refused by name if absent.
template <typename Read>
auto read_group_attribute(const std::string& path, const std::string& group, const std::string& name, Read read) {
  return reading(path, [&] {
    const hdf5::Id file = hdf5::open_for_reading(path);
    const hdf5::Id g = hdf5::open_group_for_reading(path, file.get(), group);
    if (check(H5Aexists(g.get(), name.c_str()), "look up attribute " + name) <= 0)
      throw InputError(path + ": attribute " + name + " of group " + group + " is missing");
    return read(g.get());
  });
}

}  // namespace

double read_double_attribute(const std::string& path, const std::string& group, const std::string& name) {
  return read_group_attribute(path, group, name, [&](hid_t g) { return hdf5::read_double_attribute(g, name); });
}

std::string read_string_attribute(const std::string& path, const std::string& group, const std::string& name) {
  return read_group_attribute(path, group, name, [&](hid_t g) { return hdf5::read_string_attribute(g, name); });
}

std::vector<std::string> read_string_array_attribute(const std::string& path, const std::string& group,
                                                     const std::string& name) {
  return read_group_attribute(path, group, name, [&](hid_t g) { return hdf5::read_string_array_attribute(g, name); });
}

bool has_group(const std::string& path, const std::string& group) {
  return reading(path, [&] {
    const hdf5::Id file = hdf5::open_for_reading(path);
    return hdf5::exists(file.get(), group);
  });
}

std::vector<std::string> list_groups(const std::string& path, const std::string& parent) {
  return reading(path, [&] {
    const hdf5::Id file = hdf5::open_for_reading(path);
    const hdf5::Id g = hdf5::open_group_for_reading(path, file.get(), parent);
    std::vector<std::string> names;
    auto collect = [](hid_t group, const char* name, const H5L_info_t*, void* data) -> herr_t {
      const hid_t object = H5Oopen(group, name, H5P_DEFAULT);
      if (object < 0) return -1;
      if (H5Iget_type(object) == H5I_GROUP) static_cast<std::vector<std::string>*>(data)->push_back(name);
      H5Oclose(object);
      return 0;
    };
    check(H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names), "list " + parent);
    return names;
  });
}

}  // namespace triax::io
