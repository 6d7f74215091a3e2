#include "io/program.hpp"

#include <omp.h>

#include <exception>
#include <iostream>

#include "core/input_error.hpp"

namespace triax::io {

Config load_config(const std::optional<std::string>& config_path, const std::vector<std::string>& sets) {
  Config config = config_path ? Config::from_file(*config_path) : Config();
  for (const auto& s : sets) config.set(s);
  return config;
}

int use_threads(int threads) {
  if (threads < 0) throw InputError("--threads = " + std::to_string(threads) + " is outside the allowed range [0, inf) (0 = all cores)");
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
}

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

}  // namespace triax::io
