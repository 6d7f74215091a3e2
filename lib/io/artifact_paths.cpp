#include "io/artifact_paths.hpp"

namespace triax::io {
namespace {

std::string without_h5(const std::string& out_path) {
  const std::string suffix = ".h5";
  const bool has = out_path.size() > suffix.size() && out_path.ends_with(suffix);
  return has ? out_path.substr(0, out_path.size() - suffix.size()) : out_path;
}

}  // namespace

std::string checkpoint_path_for(const std::string& out_path) { return without_h5(out_path) + ".checkpoint.h5"; }
std::string run_record_path_for(const std::string& out_path) { return without_h5(out_path) + ".run.yaml"; }

}  // namespace triax::io
