// A guide keyed in Blender (an empty "Guide", exported as GLB) is followed by
// `papilio plan`: the flight's beat-mean centre stays on the guide's path and
// on its clock. Skipped with a visible notice where `blender` is not on PATH.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/export/fbx_export.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

TEST(BlenderGuide, AnEmptyKeyedInBlenderIsFollowedOnItsPathAndClock) {
  const auto blender = io::find_program_on_path("blender");
  if (!blender) {
    std::cerr << "NOTICE: blender is not on PATH: skipping the Blender guide check "
                 "(apt-get install blender to run it)\n";
    GTEST_SKIP() << "blender is not on PATH (apt-get install blender)";
  }
  const fs::path dir = fresh_folder("blender", "guide");
  const fs::path script = fs::path(PAPILIO_SOURCE_DIR) / "tests/export/blender_make_guide.py";
  const CommandResult made =
      run_command(blender->string() + " -b --factory-startup --python-exit-code 1 --python " +
                      script.string() + " -- " + (dir / "guide.glb").string(),
                  true);
  ASSERT_EQ(made.exit_code, 0) << made.out;
  std::ofstream(dir / "scene.toml") << "[path]\nfile = \"guide.glb\"\nnode = \"Guide\"\n";
  const CommandResult r = run_papilio("plan --scene " + (dir / "scene.toml").string() + " --out " +
                                      (dir / "controls.csv").string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::cout << "Blender guide: mean deviation " << j["mean_deviation_m"]
            << " m, largest time error " << j["max_time_error_m"] << " m\n";
  EXPECT_LT(j["mean_deviation_m"].get<double>(), 0.10);  // the bound for 3D paths
  EXPECT_LT(j["max_time_error_m"].get<double>(), 0.05);  // a timed waypoint's 5 cm, all along
  // The guide's last key is at frame 144 of 24 fps: the flight covers it.
  EXPECT_GE(j["duration_s"].get<double>(), 6.0);
  EXPECT_GT(j["max_bank_deg"].get<double>(), 2.0);  // it turns, so it banks
}

}  // namespace
}  // namespace papilio::testing
