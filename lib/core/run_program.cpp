#include "core/run_program.hpp"

#include <exception>
#include <iostream>

#include "core/input_error.hpp"

namespace triax::core {

int run_program(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << program << ": failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace triax::core
