#include "io/checkpoint_file.hpp"

#include <filesystem>
#include <stdexcept>

#include "core/input_error.hpp"
#include "io/hdf5.hpp"

namespace triax::io {
namespace {

namespace fs = std::filesystem;
using hdf5::check;

// Recorded states and tables become one HDF5 path component each, so a
// name with '/' would silently nest groups and read back as another name.
void check_name(const std::string& path, const std::string& kind, const std::string& name) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw std::invalid_argument(path + ": cannot write the checkpoint: " + kind + " name '" + name +
                                "' is empty, '.' or contains '/'");
}

using hdf5::reading;

[[noreturn]] void refuse(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

hdf5::Id open_for_reading(const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) refuse(path, "no such file");
  if (fs::is_directory(path, error)) refuse(path, "is a directory, not an HDF5 file");
  if (H5Fis_hdf5(path.c_str()) <= 0) refuse(path, "not an HDF5 file");
  return hdf5::Id(check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot be opened"), H5Fclose);
}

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

void write_checkpoint(const std::string& path, const Provenance& provenance,
                      const protocols::ProtocolCheckpoint& checkpoint) {
  // Refuse before writing anything: a half-made checkpoint is never renamed
  // into place, but an early, named refusal is clearer.
  for (const auto& [name, table] : checkpoint.tables) {
    check_name(path, "table", name);
    if (table.columns.empty() && !table.rows.empty())
      throw std::invalid_argument(path + ": cannot write the checkpoint: table " + name +
                                  " has rows but no columns, which a column-wise table cannot hold");
  }
  for (const auto& entry : checkpoint.states) check_name(path, "state", entry.first);

  ArtifactWriter writer(path, provenance);
  writer.set_attribute("/", "protocol", checkpoint.protocol);
  // Confining pressure is a label of published states, not engine state.
  writer.write_state("/system", checkpoint.system, "checkpoint", 0.0);

  std::vector<std::string> names, units;
  std::vector<double> values;
  for (const auto& [name, value] : checkpoint.scalars) {
    names.push_back(name);
    values.push_back(value);
    units.emplace_back("");  // the protocol's own counters and targets: it knows their units
  }
  writer.write_table("/scalars", names, {values}, units);
  for (const auto& [name, table] : checkpoint.tables)
    writer.write_table("/tables/" + name, table.columns, table.rows, table.units);
  for (const auto& [name, state] : checkpoint.states) writer.write_state("/states/" + name, state, "checkpoint", 0.0);
  writer.commit();
}

protocols::ProtocolCheckpoint read_checkpoint(const std::string& path) {
  return reading(path, [&] {
    protocols::ProtocolCheckpoint checkpoint;
    bool has_tables = false, has_states = false;
    {
      const hdf5::Id file = open_for_reading(path);
      checkpoint.protocol = required_string(path, file.get(), "protocol", "checkpoint");
      if (!hdf5::exists(file.get(), "/system")) refuse(path, "group /system is missing: not a triax checkpoint");
      if (!hdf5::exists(file.get(), "/scalars")) refuse(path, "group /scalars is missing: not a triax checkpoint");
      // Absent groups are empty maps (HDF5 groups cost nothing to omit).
      has_tables = hdf5::exists(file.get(), "/tables");
      has_states = hdf5::exists(file.get(), "/states");
    }
    checkpoint.system = read_state(path, "/system");

    const protocols::Table scalars = read_table(path, "/scalars");
    if (!scalars.columns.empty() && scalars.rows.size() != 1)
      refuse(path, "/scalars has " + std::to_string(scalars.rows.size()) + " rows, expected 1");
    for (std::size_t c = 0; c < scalars.columns.size(); ++c)
      checkpoint.scalars.emplace(scalars.columns[c], scalars.rows[0][c]);

    if (has_tables)
      for (const std::string& name : list_groups(path, "/tables"))
        checkpoint.tables.emplace(name, read_table(path, "/tables/" + name));
    if (has_states)
      for (const std::string& name : list_groups(path, "/states"))
        checkpoint.states.emplace(name, read_state(path, "/states/" + name));
    return checkpoint;
  });
}

Provenance read_provenance(const std::string& path) {
  return reading(path, [&] {
    const hdf5::Id file = open_for_reading(path);
    Provenance provenance;
    provenance.program = required_string(path, file.get(), "program", "artifact");
    provenance.program_version = required_string(path, file.get(), "program_version", "artifact");
    provenance.parameters_yaml = required_string(path, file.get(), "parameters", "artifact");
    if (!has_attribute(file.get(), "inputs")) refuse(path, "attribute inputs of / is missing: not a triax artifact");
    provenance.input_hashes = hdf5::read_string_array_attribute(file.get(), "inputs");
    return provenance;
  });
}

protocols::Table read_table(const std::string& path, const std::string& group) {
  return reading(path, [&] {
    const hdf5::Id file = open_for_reading(path);
    if (!hdf5::exists(file.get(), group)) refuse(path, "group " + group + " is missing");
    const hdf5::Id table(check(H5Oopen(file.get(), group.c_str(), H5P_DEFAULT), "open " + group), H5Oclose);
    if (H5Iget_type(table.get()) != H5I_GROUP) refuse(path, group + " is not a group");
    if (!has_attribute(table.get(), "columns"))
      refuse(path, "attribute columns of " + group + " is missing: not a table");

    protocols::Table result;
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

}  // namespace triax::io
