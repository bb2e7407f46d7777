#pragma once
// Helpers shared by the model/glTF tests: a scratch folder per test.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace papilio::test {

inline std::filesystem::path scratch_dir(const std::string& tag) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("papilio_" + tag + "_" + std::to_string(::getpid()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::filesystem::path butterfly_asset() {
  return std::filesystem::path(PAPILIO_SOURCE_DIR) / "assets" / "butterfly.glb";
}

}  // namespace papilio::test
