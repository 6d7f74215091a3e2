#pragma once
// A stage owns its keys: a protocol's SettingsError names a field, and the
// stage names the key it read that field from.
#include <map>
#include <string>

#include "core/input_error.hpp"
#include "protocols/settings_error.hpp"

namespace triax::stage {

// Which key each settings field was read from.
using KeyOfField = std::map<std::string, std::string>;

// Calls `make` (a protocol's validate or constructor) and returns what it
// returns; a SettingsError leaves as an InputError that names the key
// ("FILE (or --set): shear.servo_gain: must be in (0, 1]").
template <class Make>
auto with_keys(const KeyOfField& keys, const std::string& source, Make&& make) -> decltype(make()) {
  try {
    return make();
  } catch (const protocols::SettingsError& e) {
    const auto key = keys.find(e.field());
    const std::string name = key != keys.end() ? key->second : e.field();
    throw InputError(source + " (or --set): " + name + ": " + e.message());
  }
}

}  // namespace triax::stage
