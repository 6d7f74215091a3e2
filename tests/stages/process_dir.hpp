#pragma once
// A folder of this test process's own under the test temp directory:
// ctest -j runs each test in a process of its own, and tests that make a
// shared input in one fixed folder race (one removes it while another
// writes). Removed when the process ends.
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include <gtest/gtest.h>

namespace triax::testing {

class ProcessDir {
 public:
  explicit ProcessDir(const std::string& name)
      : path_(std::filesystem::path(::testing::TempDir()) / (name + "." + std::to_string(::getpid()))) {}
  ~ProcessDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ProcessDir(const ProcessDir&) = delete;
  ProcessDir& operator=(const ProcessDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace triax::testing
