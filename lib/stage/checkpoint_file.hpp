#pragma once
// Checkpoints of resumable protocols as HDF5 files. Layout of a checkpoint
// file:
//   root attributes: provenance (as every artifact) + protocol (string)
//   /system          the engine state (state_file.hpp layout, stage "checkpoint")
//   /scalars         a table with one row: one column per scalar
//   /tables/<name>   each table (write_table layout)
//   /states/<name>   each recorded state
// Reading it back gives a ProtocolCheckpoint equal bit for bit.
#include <string>
#include <utility>

#include "core/input_error.hpp"
#include "io/artifact_file.hpp"
#include "protocols/resumable.hpp"
#include "protocols/settings_error.hpp"

namespace triax::stage {

// Written to a temporary name and renamed (an older checkpoint at `path`
// stays valid until the new one is complete).
void write_checkpoint(const std::string& path, const io::Provenance& provenance,
                      const protocols::ProtocolCheckpoint& checkpoint);
// InputError naming the file if it is not a triax checkpoint.
protocols::ProtocolCheckpoint read_checkpoint(const std::string& path);

// The protocol make(checkpoint) builds from the checkpoint at `path`. A
// protocol refuses a checkpoint it cannot continue from with an InputError
// saying why ("pack checkpoint: made with another ..."); here it gains the
// file's name. Its SettingsErrors pass unchanged: the stage names their keys.
template <typename Make>
auto resume_from(const std::string& path, Make&& make) {
  const protocols::ProtocolCheckpoint checkpoint = read_checkpoint(path);
  try {
    return std::forward<Make>(make)(checkpoint);
  } catch (const protocols::SettingsError&) {
    throw;
  } catch (const InputError& error) {
    throw InputError(path + ": " + error.what());
  }
}

}  // namespace triax::stage
