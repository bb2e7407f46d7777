// The Khronos glTF validator (npm package gltf-validator, run with node)
// reports no errors for papilio's .gltf and .glb. `bash cmake/setup.sh test`
// installs node and the validator (into <build>/npm); without them this test
// fails rather than skips.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/export/fbx_export.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

const std::filesystem::path kNpmPrefix = std::filesystem::path(PAPILIO_BINARY_DIR) / "npm";
const std::filesystem::path kScript =
    std::filesystem::path(PAPILIO_SOURCE_DIR) / "tests" / "export" / "validate_gltf.js";

CommandResult run(const std::string& command) { return run_command(command, true); }

void validate(const std::string& format, const std::string& extra = "") {
  const auto node = io::find_program_on_path("node");
  ASSERT_TRUE(node) << "node is not on PATH; `bash cmake/setup.sh test` installs nodejs";
  ASSERT_TRUE(
      std::filesystem::exists(kNpmPrefix / "node_modules" / "gltf-validator" / "package.json"))
      << "gltf-validator is missing under " << kNpmPrefix
      << "; `bash cmake/setup.sh test` installs it (npm install --prefix <build>/npm "
         "gltf-validator)";
  const auto dir = std::filesystem::temp_directory_path() /
                   ("papilio_validate_" + format + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto file = dir / ("flight." + format);
  const CommandResult e = run_papilio("export --format " + format + " --out " + file.string() +
                                      " --set simulation.duration_s=2" + extra);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  const CommandResult v = run(node->string() + " " + kScript.string() + " " + kNpmPrefix.string() +
                              " " + file.string());
  ASSERT_EQ(v.exit_code, 0) << v.out;
  const auto report = nlohmann::json::parse(v.out);
  EXPECT_EQ(report["numErrors"], 0) << v.out;
  EXPECT_EQ(report["numWarnings"], 0) << v.out;
  std::filesystem::remove_all(dir);
}

TEST(ExportValidator, GltfHasNoErrors) { validate("gltf"); }
TEST(ExportValidator, GlbHasNoErrors) { validate("glb"); }
// A flock: a node tree per butterfly, sharing the meshes, with scale keys.
TEST(ExportValidator, AFlocksGlbHasNoErrors) { validate("glb", " --set flock.count=5"); }

}  // namespace
}  // namespace papilio::testing
