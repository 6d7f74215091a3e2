#include "pipeline/program_lookup.hpp"

#include <cstdlib>
#include <filesystem>

#include "core/input_error.hpp"
#include "core/hash.hpp"
#include "core/process.hpp"

namespace triax::pipeline {

namespace fs = std::filesystem;

ProgramLookup::ProgramLookup(std::vector<std::string> directories) : directories_(std::move(directories)) {}

ProgramLookup ProgramLookup::beside_executable_then_path() {
  std::vector<std::string> directories;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) directories.push_back(self.parent_path().string());
  if (std::getenv("PATH") != nullptr)
    for (std::string& directory : core::path_directories()) directories.push_back(std::move(directory));
  return ProgramLookup(std::move(directories));
}

std::string ProgramLookup::find(const std::string& name) const {
  if (name.empty() || name.find('/') != std::string::npos)
    throw InputError("program '" + name + "': expected a program name without '/' (it is looked up beside triax, then on PATH)");
  for (const std::string& directory : directories_) {
    const fs::path candidate = fs::path(directory) / name;
    std::error_code error;
    if (core::is_executable(candidate.string())) return fs::absolute(candidate, error).lexically_normal().string();
  }
  std::string looked;
  for (const std::string& directory : directories_) looked += (looked.empty() ? "" : ", ") + directory;
  throw InputError("program " + name + " not found (looked in " + (looked.empty() ? "nowhere: no PATH" : looked) +
                   "); build it, or install every program into one bin/ with cmake --install");
}

const ProgramIdentity& ProgramIdentities::of(const std::string& name) {
  auto found = known_.find(name);
  if (found == known_.end()) {
    std::string path = lookup_.find(name);
    std::string hash = core::file_hash(path);
    found = known_.emplace(name, ProgramIdentity{std::move(path), std::move(hash)}).first;
  }
  return found->second;
}

}  // namespace triax::pipeline
