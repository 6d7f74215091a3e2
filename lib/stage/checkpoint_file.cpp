#include "stage/checkpoint_file.hpp"

#include <stdexcept>

#include "core/input_error.hpp"
#include "io/artifact_file.hpp"
#include "io/state_file.hpp"

namespace triax::stage {
namespace {

// Recorded states and tables become one HDF5 path component each, so a
// name with '/' would silently nest groups and read back as another name.
void check_name(const std::string& path, const std::string& kind, const std::string& name) {
  if (name.empty() || name == "." || name.find('/') != std::string::npos)
    throw std::invalid_argument(path + ": cannot write the checkpoint: " + kind + " name '" + name +
                                "' is empty, '.' or contains '/'");
}

[[noreturn]] void refuse(const std::string& path, const std::string& what) { throw InputError(path + ": " + what); }

}  // namespace

void write_checkpoint(const std::string& path, const io::Provenance& provenance,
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

  io::ArtifactWriter writer(path, provenance);
  writer.set_attribute("/", "protocol", checkpoint.protocol);
  // Confining pressure is a label of published states, not engine state.
  io::write_state(writer, "/system", checkpoint.system, "checkpoint", 0.0);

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
  for (const auto& [name, state] : checkpoint.states) io::write_state(writer, "/states/" + name, state, "checkpoint", 0.0);
  writer.commit();
}

protocols::ProtocolCheckpoint read_checkpoint(const std::string& path) {
  protocols::ProtocolCheckpoint checkpoint;
  if (!io::has_attribute(path, "/", "protocol"))
    refuse(path, "attribute protocol of / is missing: not a triax checkpoint");
  checkpoint.protocol = io::read_string_attribute(path, "/", "protocol");
  if (!io::has_group(path, "/system")) refuse(path, "group /system is missing: not a triax checkpoint");
  if (!io::has_group(path, "/scalars")) refuse(path, "group /scalars is missing: not a triax checkpoint");
  // Absent groups are empty maps (HDF5 groups cost nothing to omit).
  const bool has_tables = io::has_group(path, "/tables"), has_states = io::has_group(path, "/states");
  checkpoint.system = io::read_state(path, "/system");

  const core::Table scalars = io::read_table(path, "/scalars");
  if (!scalars.columns.empty() && scalars.rows.size() != 1)
    refuse(path, "/scalars has " + std::to_string(scalars.rows.size()) + " rows, expected 1");
  for (std::size_t c = 0; c < scalars.columns.size(); ++c)
    checkpoint.scalars.emplace(scalars.columns[c], scalars.rows[0][c]);

  if (has_tables)
    for (const std::string& name : io::list_groups(path, "/tables"))
      checkpoint.tables.emplace(name, io::read_table(path, "/tables/" + name));
  if (has_states)
    for (const std::string& name : io::list_groups(path, "/states"))
      checkpoint.states.emplace(name, io::read_state(path, "/states/" + name));
  return checkpoint;
}

}  // namespace triax::stage
