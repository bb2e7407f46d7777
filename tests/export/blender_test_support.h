#pragma once
// Shared by the Blender tests (blender_*_test.cpp): a fixture that finds the
// `blender` binary, or skips the test with a visible notice where it is not
// on PATH, runs one of this folder's Python scripts in it, and gives the
// tests their scratch folders.

#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "io/file/child_process.h"
#include "support/command_line.h"

namespace papilio::testing {

class BlenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto blender = io::find_program_on_path("blender");
    if (!blender) {
      const ::testing::TestInfo& test = *::testing::UnitTest::GetInstance()->current_test_info();
      std::cerr << "NOTICE: blender is not on PATH: skipping " << test.test_suite_name() << "."
                << test.name() << " (apt-get install blender to run it)\n";
      GTEST_SKIP() << "blender is not on PATH (apt-get install blender)";
    }
    blender_ = *blender;
  }

  // Runs tests/export/`script` in Blender (in the background, factory
  // settings, a Python error failing the run) with `args` after "--";
  // stdout and stderr together.
  CommandResult run_blender_script(const std::string& script, const std::string& args) const {
    const std::filesystem::path file =
        std::filesystem::path(PAPILIO_SOURCE_DIR) / "tests" / "export" / script;
    return run_command(blender_.string() + " -b --factory-startup --python-exit-code 1 --python " +
                           file.string() + " -- " + args,
                       true);
  }

  // An empty folder test_scratch/blender/`name` in the build tree.
  static std::filesystem::path scratch_folder(const std::string& name) {
    return fresh_folder("blender", name);
  }

 private:
  std::filesystem::path blender_;
};

}  // namespace papilio::testing
