#pragma once
// What the io tests share: a fresh directory per test, and the message of
// the InputError an action throws.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/input_error.hpp"

namespace triax::io::testing {

// A fresh directory per test (suite/test under gtest's temp dir), so that
// tests never see each other's files.
class FreshDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) / info->test_suite_name() / info->name();
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::filesystem::path dir_;
};

// The message of the InputError that `action` throws ("" if none).
template <typename Action>
std::string error_of(Action action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

}  // namespace triax::io::testing
