#pragma once
// How a protocol refuses its settings: by the field of its settings
// struct. A protocol knows no config keys; the stage that read the field
// from a key names the key (stage/settings_keys.hpp), so the user reads
// "shear.servo_gain: ..." and a library caller reads "servo_gain: ...".
#include <string>
#include <utility>

#include "core/input_error.hpp"

namespace triax::protocols {

class SettingsError : public InputError {
 public:
  SettingsError(std::string field, const std::string& message)
      : InputError(field + ": " + message), field_(std::move(field)), message_(message) {}
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }  // without the field

 private:
  std::string field_;
  std::string message_;
};

}  // namespace triax::protocols
