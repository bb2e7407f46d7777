// papilio plan from the outside: the schedule it writes replays to its own
// trajectory exactly, its JSON report, and its exit-2 cases.
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHoverScene = R"([[path.waypoint]]
position_m = [0.0, -0.5, 3.0]
hover_s = 2.0

[[path.waypoint]]
position_m = [0.0, -0.5, 6.0]
hover_s = 1.0
)";

TEST(PlanCommand, SimulateReplaysThePlannedScheduleToThePlansOwnTrajectory) {
  const fs::path dir = fresh_folder("cli", "plan_replay");
  std::ofstream(dir / "scene.toml") << kHoverScene;
  const CommandResult plan =
      run_papilio("plan --scene " + (dir / "scene.toml").string() + " --out " +
                  (dir / "out/controls.csv").string() + " --trajectory " +
                  (dir / "planned.csv").string() + " --json");
  ASSERT_EQ(plan.exit_code, 0) << plan.err;
  const CommandResult replay =
      run_papilio("simulate --quiet --controls " + (dir / "out/controls.csv").string() + " --out " +
                  (dir / "replayed.csv").string());
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const std::string planned = file_text(dir / "planned.csv");
  EXPECT_GT(planned.size(), 1000u);
  EXPECT_TRUE(planned == file_text(dir / "replayed.csv")) << "replay differs from the plan";

  const auto j = nlohmann::json::parse(plan.out);
  ASSERT_EQ(j["waypoints"].size(), 2u);
  for (const auto& w : j["waypoints"]) {
    EXPECT_LT(w["miss_m"].get<double>(), 0.05);
    EXPECT_LT(w["hover_max_deviation_m"].get<double>(), 0.01);
    EXPECT_GT(w["reached_s"].get<double>(), 0.0);
  }
  for (const char* key : {"mean_deviation_m", "rms_deviation_m", "max_deviation_m", "max_bank_deg",
                          "planning_s", "half_strokes", "half_strokes_simulated", "duration_s"})
    EXPECT_TRUE(j.contains(key)) << key;
  const std::string header = file_text(dir / "out/controls.csv").substr(0, 42);
  EXPECT_EQ(header, "t_start_s,t_end_s,stroke,phi_deg,bank_deg\n");
}

TEST(PlanCommand, BadPathsAreExitTwoWithNothingWritten) {
  const fs::path dir = fresh_folder("cli", "plan_bad");
  struct Case {
    std::string scene, says;
  } cases[] = {
      {"[render]\nfps = 30\n", "the scene has no [path]"},
      {"[[path.waypoint]]\nposition_m = [0.0, 0.0, 4.0]\nspeed_m_s = 6.0\n",
       "speed_m_s = 6 is above the model's largest forward speed"},
      {"[[path.waypoint]]\nposition_m = [0.0, 4.0]\n", "must be an array of 3 numbers"},
      {"[[path.waypoint]]\nposition_m = [0.0, 0.0, 4.0]\nhover = 2\n",
       "unknown key 'path.waypoint[1].hover'"},
      {"[[path.waypoint]]\nposition_m = [0.0, 0.0, 4.0]\ntime_s = -1\n",
       "'path.waypoint[1].time_s' must be a number in (0, 3600]"},
      {"[path]\ncruise_speed_m_s = 2.0\n", "[path] needs at least one [[path.waypoint]]"},
      {"[path]\nfile = \"g.csv\"\n[[path.waypoint]]\nposition_m = [0.0, 0.0, 4.0]\n",
       "a guide file or [[path.waypoint]], not both"},
      {"[path]\nnode = \"Guide\"\n", "node names a node of a guide file; add file"},
      {"[path]\nfile = 3\n", "key 'path.file' must be a non-empty string"},
      {"[path]\nfile = \"missing.csv\"\n", "missing.csv' cannot be read (missing or not a regular file)"},
      {"[path]\nfile = \"g.csv\"\nnode = \"Guide\"\n", "a CSV guide has no nodes"},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / "scene.toml") << c.scene;
    const CommandResult r = run_papilio("plan --scene " + (dir / "scene.toml").string() +
                                        " --out " + (dir / "c.csv").string());
    EXPECT_EQ(r.exit_code, 2) << c.scene;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "c.csv"));
  }
}

// A flight planned from waypoints (a climb into a left turn of radius 3 m),
// exported as a DCC tool sees it, is the guide of a second plan: the body node
// of the GLB, and the same flight as a CSV of t,x,y,z (a trajectory has them).
TEST(PlanCommand, FollowsAGuideNodeOfItsOwnExportAndACsvGuide) {
  const fs::path dir = fresh_folder("cli", "plan_guide");
  std::ofstream(dir / "waypoints.toml") << R"([[path.waypoint]]
position_m = [0.0, 0.5, 4.0]
[[path.waypoint]]
position_m = [0.4019, 0.5, 5.5]
[[path.waypoint]]
position_m = [1.5, 0.5, 6.598]
[[path.waypoint]]
position_m = [3.0, 0.5, 7.0]
[[path.waypoint]]
position_m = [5.0, 0.5, 7.0]
)";
  const std::string scene = " --scene " + (dir / "waypoints.toml").string();
  ASSERT_EQ(
      run_papilio("export --quiet" + scene + " --fps 30 --out " + (dir / "flight.glb").string())
          .exit_code,
      0);
  ASSERT_EQ(
      run_papilio("plan --quiet" + scene + " --out " + (dir / "first.csv").string()).exit_code, 0);
  ASSERT_EQ(run_papilio("simulate --quiet --controls " + (dir / "first.csv").string() +
                        " --stride 400 --out " + (dir / "guide.csv").string())
                .exit_code,
            0);
  for (const char* guide : {"file = \"flight.glb\"\nnode = \"body\"\n", "file = \"guide.csv\"\n"}) {
    std::ofstream(dir / "guided.toml") << "[path]\n" << guide;
    const CommandResult r = run_papilio("plan --scene " + (dir / "guided.toml").string() +
                                        " --out " + (dir / "second.csv").string() + " --json");
    ASSERT_EQ(r.exit_code, 0) << guide << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_LT(j["mean_deviation_m"].get<double>(), 0.10) << guide;  // the issue's 3D bound
    // The keys are timed: within a timed waypoint's 5 cm at every time.
    EXPECT_LT(j["max_time_error_m"].get<double>(), 0.05) << guide;
    EXPECT_GT(j["max_bank_deg"].get<double>(), 5.0) << guide;  // banked into the turn
    EXPECT_GT(j["duration_s"].get<double>(), 6.0) << guide;
  }
}

TEST(PlanCommand, ExportOfASceneWithAPathPlansItFirst) {
  const fs::path dir = fresh_folder("cli", "plan_export");
  std::ofstream(dir / "scene.toml") << kHoverScene;
  const CommandResult r =
      run_papilio("export --quiet --scene " + (dir / "scene.toml").string() +
                  " --format gltf --fps 10 --out " + (dir / "flight.gltf").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "flight.gltf"));
}

}  // namespace
}  // namespace papilio::testing
