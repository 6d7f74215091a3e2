#pragma once
// Artifacts (HDF5 files) and the specimen state in them. Stages talk only
// through these files and other tools read them (h5py, ParaView, reviewers'
// scripts), so the layout below is a public interface (INTERFACES.md):
// keep the names, add beside them.
//
// A specimen state is one group G ("/" or e.g. "/states/100000"):
//   G/particles/position          float64 [N,3]  m       centres
//   G/particles/radius            float64 [N]    m
//   G/particles/velocity          float64 [N,3]  m/s     at the half step t - dt/2
//   G/particles/angular_velocity  float64 [N,3]  rad/s   at the half step
//   G/particles/fraction          uint8   [N]    1       0 = coarse, 1 = fine
//   G/contacts/pairs              int64   [M,2]  1       i < j, sorted by (i, j)
//   G/contacts/shear_force        float64 [M,3]  N       stored tangential force on j
//   G/walls/position              float64 [6]    m       x-, x+, y-, y+, z-, z+ planes
//   G/walls/stress                float64 [6]    Pa      normal force / current area
//   G/walls/velocity *            float64 [6]    m/s     along +axis
//   G/walls/normal_force *        float64 [6]    N       (the stress before division)
//   G/walls/contact_stiffness *   float64 [6]    N/m     summed normal stiffness
//   G/walls/contact_count *       int32   [6]    1
//   G/walls/servo *               uint8   [6]    1       1 = servo-controlled
//   G/walls/target_stress *       float64 [6]    Pa      servo target
//   G/walls/gain_factor *         float64 [6]    1       servo beta
//   G/walls/max_speed *           float64 [6]    m/s     servo speed cap
// every dataset with a string attribute "units"; attributes of G:
//   stage string, friction (1), confining_pressure (Pa), time * (s),
//   step * (uint64), density * (kg/m^3), stiffness_per_radius * (N/m per m),
//   wall_stiffness * (N/m), damping * (1), timestep_safety * (1),
//   density_scale * (1), neighbour_skin * (fraction of the smallest radius).
// The starred items are triax's additions. read_state requires the rest
// and defaults a missing starred item (0, servo off, dem::Material and
// dem::Numerics defaults; normal_force = stress * area), so that a state
// written by another tool to the public table can be read.
//
// Every artifact's root carries provenance attributes: program,
// program_version, parameters (the resolved YAML), inputs (string array).
// Files are byte-reproducible: no timestamps, fixed write order.
#include <concepts>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "dem/system.hpp"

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

  // The layout above at `group`, created with its parents if absent.
  // Refuses (std::invalid_argument) history pairs that are not i < j sorted.
  void write_state(const std::string& group, const dem::SystemState& state, const std::string& stage,
                   double confining_pressure);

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

  // Close the file and move it into place. Nothing may be written after.
  void commit();

  const std::string& path() const { return path_; }

 private:
  std::int64_t file() const;  // the open file's hid_t; throws after commit

  std::string path_;
  std::string temp_path_;
  std::int64_t file_ = -1;  // hid_t, kept out of this header with <hdf5.h>
};

// The state in group `group` of file `path`. Bad input (no such file, not
// HDF5, a missing or ill-shaped dataset, bad pair indices) is an InputError
// naming the file and the object, e.g.
//   "state.h5: /particles/radius is missing: not a specimen state".
dem::SystemState read_state(const std::string& path, const std::string& group = "/");

// The stage label of a state (not part of dem::SystemState).
struct StateLabel {
  std::string stage;
  double confining_pressure = 0.0;  // Pa
};
StateLabel read_state_label(const std::string& path, const std::string& group = "/");

// Attributes of a group of an artifact ("/" for the root), for readers
// such as triax-fit that take only a few numbers from a file. InputError
// naming the file, the group and the attribute when one is missing.
bool has_attribute(const std::string& path, const std::string& group, const std::string& name);
double read_double_attribute(const std::string& path, const std::string& group, const std::string& name);
std::string read_string_attribute(const std::string& path, const std::string& group, const std::string& name);
// A string array attribute (e.g. /summary's "groups"), one string per element.
std::vector<std::string> read_string_array_attribute(const std::string& path, const std::string& group,
                                                     const std::string& name);

// The names of the groups directly below `parent` (e.g. "/states"), in
// HDF5's name order (lexicographic: "100000" before "20000"). InputError if
// the file or the group is missing.
std::vector<std::string> list_groups(const std::string& path, const std::string& parent);

}  // namespace triax::io
