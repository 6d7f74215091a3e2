#include "pipeline/program_lookup.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "core/input_error.hpp"
#include "core/hash.hpp"

namespace triax::pipeline {

namespace fs = std::filesystem;

ProgramLookup::ProgramLookup(std::vector<std::string> directories) : directories_(std::move(directories)) {}

ProgramLookup ProgramLookup::beside_executable_then_path() {
  std::vector<std::string> directories;
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (!error) directories.push_back(self.parent_path().string());
  if (const char* path = std::getenv("PATH")) {
    const std::string entries = path;
    std::size_t start = 0;
    while (start <= entries.size()) {
      const std::size_t end = std::min(entries.find(':', start), entries.size());
      // An empty entry means the current directory (POSIX).
      directories.push_back(end > start ? entries.substr(start, end - start) : ".");
      start = end + 1;
    }
  }
  return ProgramLookup(std::move(directories));
}

std::string ProgramLookup::find(const std::string& name) const {
  if (name.empty() || name.find('/') != std::string::npos)
    throw InputError("program '" + name + "': expected a program name without '/' (it is looked up beside triax, then on PATH)");
  for (const std::string& directory : directories_) {
    const fs::path candidate = fs::path(directory) / name;
    std::error_code error;
    if (fs::is_regular_file(candidate, error) && ::access(candidate.c_str(), X_OK) == 0)
      return fs::absolute(candidate, error).lexically_normal().string();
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
