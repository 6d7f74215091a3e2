#pragma once
// HDF5 artifacts, whatever they hold: the provenance every artifact's root
// carries, a writer that only ever leaves complete files, tables, datasets
// and attributes, and their reading back. The specimen state's layout is
// state_file.hpp's; the HDF5 calls are hdf5.hpp's.
//
// Every artifact's root carries provenance attributes: program,
// program_version, parameters (the resolved YAML), inputs (string array).
// Files are byte-reproducible: no timestamps, fixed write order.
#include <concepts>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/table.hpp"

namespace triax::io {

struct Provenance {
  std::string program;
  std::string program_version;
  std::string parameters_yaml;            // the resolved configuration
  std::vector<std::string> input_hashes;  // one per input artifact
};

// One HDF5 artifact, written to PATH.tmp-<pid> and renamed to PATH by
// commit(): a run that fails (throws, is killed) never leaves a partial
// PATH nor clobbers an existing one. Destroying it uncommitted removes the
// temporary file. HDF5 failures throw std::runtime_error naming the file.
class ArtifactWriter {
 public:
  ArtifactWriter(const std::string& path, const Provenance& provenance);
  ~ArtifactWriter();
  ArtifactWriter(const ArtifactWriter&) = delete;
  ArtifactWriter& operator=(const ArtifactWriter&) = delete;

  // A table as one float64 [rows] dataset per column under the group `path`
  // (e.g. /history/axial_strain), each with its units, and a string array
  // attribute "columns" on the group giving their order. Every row has one
  // value per column; columns and units pair up one to one.
  void write_table(const std::string& path, const std::vector<std::string>& columns,
                   const std::vector<std::vector<double>>& rows, const std::vector<std::string>& units);

  // One dataset at `path` (e.g. /states/peak/particles/coordination), its
  // parent groups created if absent, with a "units" attribute. `dims`
  // multiply to data.size().
  void write_doubles(const std::string& path, const std::vector<std::uint64_t>& dims,
                     const std::vector<double>& data, const std::string& units);
  void write_int32s(const std::string& path, const std::vector<std::uint64_t>& dims,
                    const std::vector<std::int32_t>& data, const std::string& units);
  void write_int64s(const std::string& path, const std::vector<std::uint64_t>& dims,
                    const std::vector<std::int64_t>& data, const std::string& units);
  void write_uint8s(const std::string& path, const std::vector<std::uint64_t>& dims,
                    const std::vector<std::uint8_t>& data, const std::string& units);
  // An empty group (e.g. one to hang attributes on), parents included.
  void create_group(const std::string& path);

  // An attribute on an existing group or dataset, replacing one of that name.
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
  void set_attribute(const std::string& object_path, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, const std::vector<std::string>& values);
  void set_attribute(const std::string& object_path, const std::string& name, const char* value) {
    set_attribute(object_path, name, std::string(value));
  }
  // Other integers (int literals would otherwise be ambiguous between the
  // double and int64 overloads).
  template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, std::int64_t>)
  void set_attribute(const std::string& object_path, const std::string& name, T value) {
    if (std::cmp_greater(value, INT64_MAX)) throw std::invalid_argument("set_attribute: " + name + " exceeds int64");
    set_attribute(object_path, name, static_cast<std::int64_t>(value));
  }

  // A layout of its own (state_file.hpp's specimen state): body(file)
  // runs with the open file's hid_t (io/hdf5.hpp), its HDF5 failures named
  // as those of the writes above.
  void write_with(const std::function<void(std::int64_t file)>& body);

  // Close the file and move it into place. Nothing may be written after.
  void commit();

  const std::string& path() const { return path_; }

 private:
  std::int64_t file() const;  // the open file's hid_t; throws after commit

  std::string path_;
  std::string temp_path_;
  std::int64_t file_ = -1;  // hid_t, kept out of this header with <hdf5.h>
};

// The provenance stored in an artifact or checkpoint (to check that a
// resume uses the same program, parameters and inputs). InputError naming
// the file if it is not a triax artifact.
Provenance read_provenance(const std::string& path);

// A table written by ArtifactWriter::write_table (columns in order, units).
core::Table read_table(const std::string& path, const std::string& group);

// Attributes of a group of an artifact ("/" for the root), for readers
// such as triax-fit that take only a few numbers from a file. InputError
// naming the file, the group and the attribute when one is missing.
bool has_attribute(const std::string& path, const std::string& group, const std::string& name);
double read_double_attribute(const std::string& path, const std::string& group, const std::string& name);
std::string read_string_attribute(const std::string& path, const std::string& group, const std::string& name);
// A string array attribute (e.g. /summary's "groups"), one string per element.
std::vector<std::string> read_string_array_attribute(const std::string& path, const std::string& group,
                                                     const std::string& name);

// Whether `group` exists in artifact `path` (every component checked).
bool has_group(const std::string& path, const std::string& group);

// The names of the groups directly below `parent` (e.g. "/states"), in
// HDF5's name order (lexicographic: "100000" before "20000"). InputError if
// the file or the group is missing.
std::vector<std::string> list_groups(const std::string& path, const std::string& parent);

}  // namespace triax::io
