#pragma once
// The exit status contract of every triax program, the runner's and the
// stages' alike: 0 success, 2 bad input, 1 anything else.
#include <functional>
#include <string>

namespace triax::core {

// Runs body, turning InputError into "PROGRAM: error: ..." and exit 2, any
// other exception into exit 1 ("PROGRAM: failed: ...").
int run_program(const std::string& program, const std::function<int()>& body);

}  // namespace triax::core
