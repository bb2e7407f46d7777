#pragma once
// Helpers shared by the model/glTF tests: a scratch folder per test.

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

namespace papilio::test {

// The folders scratch_dir made in this process, removed when it exits, so a
// passing run leaves nothing in the temp folder (ctest runs one test a
// process; a failing test's folder goes too: its message names the file).
inline std::vector<std::filesystem::path>& scratch_dirs_made() {
  static std::vector<std::filesystem::path> dirs;
  static const bool registered = [] {
    std::atexit([] {
      std::error_code ignored;
      for (const auto& dir : scratch_dirs_made()) std::filesystem::remove_all(dir, ignored);
    });
    return true;
  }();
  (void)registered;
  return dirs;
}

inline std::filesystem::path scratch_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("papilio_" + tag + "_" + std::to_string(::getpid()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  scratch_dirs_made().push_back(dir);
  return dir;
}

inline std::filesystem::path butterfly_asset() {
  return std::filesystem::path(PAPILIO_SOURCE_DIR) / "assets" / "butterfly.glb";
}

}  // namespace papilio::test
