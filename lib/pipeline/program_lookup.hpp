#pragma once
// Where the runner finds a stage program: beside its own executable first
// (the build's bin/, or the install's bin/ that `cmake --install` fills),
// then on PATH.
#include <map>
#include <string>
#include <vector>

namespace triax::pipeline {

class ProgramLookup {
 public:
  // Searches `directories` in order.
  explicit ProgramLookup(std::vector<std::string> directories);
  // The running executable's directory (/proc/self/exe), then PATH's entries.
  static ProgramLookup beside_executable_then_path();

  // The absolute path of the executable file `name` in the first directory
  // holding one. InputError naming the program and every place looked.
  std::string find(const std::string& name) const;

  const std::vector<std::string>& directories() const { return directories_; }

 private:
  std::vector<std::string> directories_;
};

// A program as a run key sees it: where it is and the hash of its bytes.
struct ProgramIdentity {
  std::string path;
  std::string hash;  // core::file_hash of the executable
};

// Each program found and hashed once per command (a rebuilt program is seen
// by the next command).
class ProgramIdentities {
 public:
  explicit ProgramIdentities(ProgramLookup lookup) : lookup_(std::move(lookup)) {}
  const ProgramIdentity& of(const std::string& name);

 private:
  ProgramLookup lookup_;
  std::map<std::string, ProgramIdentity> known_;
};

}  // namespace triax::pipeline
