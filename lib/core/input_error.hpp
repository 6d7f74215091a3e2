#pragma once
// Bad input is a value error with the offending quantity and its allowed
// range in the message; programs map it to exit status 2. Never an abort.
#include <stdexcept>
#include <string>

namespace triax {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace triax
