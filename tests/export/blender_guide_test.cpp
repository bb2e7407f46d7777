// A guide keyed in Blender (an empty "Guide", exported as GLB) is followed by
// `papilio plan`: the flight's beat-mean centre stays on the guide's path and
// on its clock. Skipped with a visible notice where `blender` is not on PATH.
#include <filesystem>
#include <fstream>
#include <iostream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "export/blender_test_support.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

using BlenderGuide = BlenderTest;

TEST_F(BlenderGuide, AnEmptyKeyedInBlenderIsFollowedOnItsPathAndClock) {
  const fs::path dir = scratch_folder("guide");
  const CommandResult made =
      run_blender_script("blender_make_guide.py", (dir / "guide.glb").string());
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
