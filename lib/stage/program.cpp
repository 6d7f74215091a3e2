#include "stage/program.hpp"

#include <omp.h>

#include "core/input_error.hpp"

namespace triax::stage {

io::Config load_config(const std::optional<std::string>& config_path, const std::vector<std::string>& sets) {
  io::Config config = config_path ? io::Config::from_file(*config_path) : io::Config();
  for (const auto& s : sets) config.set(s);
  return config;
}

int use_threads(int threads) {
  if (threads < 0) throw InputError("--threads = " + std::to_string(threads) + " is outside the allowed range [0, inf) (0 = all cores)");
  if (threads > 0) omp_set_num_threads(threads);
  return omp_get_max_threads();
}

}  // namespace triax::stage
