// papilio plan from the outside: the schedule it writes replays to its own
// trajectory exactly, its JSON report, and its exit-2 cases.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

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
      {"[path]\nfile = \"missing.csv\"\n",
       "missing.csv' cannot be read (missing or not a regular file)"},
      {"[path]\nfile = \"g.csv\"\nnode = \"Guide\"\n", "a CSV guide has no nodes"},
      // The probe's doubling back: flown tail-first before.
      {"[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\n[[path.waypoint]]\n"
       "position_m = [0.0, 0.0, 0.0]\n",
       "waypoint 1 (position_m = [0, 0, 3]): the path turns back on itself by"},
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

// A zig-zag 2 cm wide with waypoints 1 cm apart: no flight of the model can
// pass within 5 cm of each (the probe's case missed by up to 58 cm).
std::string zigzag_scene(int waypoints) {
  std::ostringstream s;
  for (int k = 1; k <= waypoints; ++k)
    s << "[[path.waypoint]]\nposition_m = [" << (k % 2 ? 0.02 : 0.0) << ", 0.0, " << 1.0 + 0.01 * k
      << "]\n";
  return s.str();
}

TEST(PlanCommand, AMissedWaypointIsExitTwoUnlessAllowed) {
  const fs::path dir = fresh_folder("cli", "plan_misses");
  std::ofstream(dir / "zigzag.toml") << zigzag_scene(40);
  const std::string plan = "plan --scene " + (dir / "zigzag.toml").string() + " --out " +
                           (dir / "c.csv").string() + " --trajectory " + (dir / "t.csv").string();
  const CommandResult refused = run_papilio(plan);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("waypoint "), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--allow-misses"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "c.csv"));
  EXPECT_FALSE(fs::exists(dir / "t.csv"));
  const CommandResult allowed = run_papilio(plan + " --allow-misses --json");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.err;
  double worst_m = 0;
  const auto report = nlohmann::json::parse(allowed.out);
  for (const auto& w : report["waypoints"]) worst_m = std::max(worst_m, w["miss_m"].get<double>());
  EXPECT_GT(worst_m, 0.05);
  EXPECT_TRUE(fs::exists(dir / "c.csv"));
  EXPECT_TRUE(fs::exists(dir / "t.csv"));
  // Every command that plans the scene's [path] says so too.
  const std::string scene = " --scene " + (dir / "zigzag.toml").string();
  for (const std::string& command :
       {"simulate --summary" + scene,
        "export --format chan --out " + (dir / "e.chan").string() + scene}) {
    const CommandResult r = run_papilio(command);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find("--allow-misses"), std::string::npos) << r.err;
    EXPECT_EQ(run_papilio(command + " --quiet --allow-misses").exit_code, 0) << command;
  }
  // So does a flock on the path, naming the member (each flies it shifted).
  for (const std::string& command : {"simulate --summary" + scene + " --set flock.count=3",
                                     "export --format chan --out " + (dir / "flock.chan").string() +
                                         scene + " --set flock.count=3"}) {
    const CommandResult r = run_papilio(command);
    EXPECT_EQ(r.exit_code, 2) << command << r.err;
    EXPECT_NE(r.err.find("'flock_0000': waypoint "), std::string::npos) << r.err;
    EXPECT_EQ(run_papilio(command + " --quiet --allow-misses").exit_code, 0) << command;
  }
}

// The probe's case: a guide circling at 10 cm radius (here at 1.2 m/s, a
// turn within the bank limit) that no beat-averaged flight can hold: it
// strayed 23.5 cm from it, and now is exit 2 unless allowed.
TEST(PlanCommand, AGuideTheFlightStraysFromIsExitTwoUnlessAllowed) {
  const fs::path dir = fresh_folder("cli", "plan_guide_strays");
  {
    std::ofstream csv(dir / "circle.csv");
    csv << "t,x,y,z\n";
    const double radius_m = 0.1, speed_m_s = 1.2;
    for (int i = 0; i <= 600; ++i) {
      const double t = 0.01 * i, angle = speed_m_s * t / radius_m;
      csv << t << "," << radius_m * (1 - std::cos(angle)) << ",0," << radius_m * std::sin(angle)
          << "\n";
    }
  }
  std::ofstream(dir / "circle.toml") << "[path]\nfile = \"circle.csv\"\n";
  const std::string plan =
      "plan --scene " + (dir / "circle.toml").string() + " --out " + (dir / "c.csv").string();
  const CommandResult refused = run_papilio(plan);
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  for (const char* part :
       {"circle.csv", "cm from the guide at t = ", "at most 5 cm", "--allow-misses"})
    EXPECT_NE(refused.err.find(part), std::string::npos) << part << "\n" << refused.err;
  EXPECT_FALSE(fs::exists(dir / "c.csv"));
  const CommandResult allowed = run_papilio(plan + " --allow-misses --json");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.err;
  const auto report = nlohmann::json::parse(allowed.out);
  EXPECT_GT(report["max_deviation_m"].get<double>(), 0.05);
  EXPECT_GT(report["max_deviation_s"].get<double>(), 0.0);
  // render plans it too, and says so before drawing a frame.
  const CommandResult render = run_papilio("render --scene " + (dir / "circle.toml").string() +
                                           " --frames 0 --output " + (dir / "f_####.png").string());
  EXPECT_EQ(render.exit_code, 2) << render.err;
  EXPECT_NE(render.err.find("cm from the guide"), std::string::npos) << render.err;
  EXPECT_FALSE(fs::exists(dir / "f_0000.png"));
  // An instance on the scene's path is held to it too, by name.
  std::ofstream(dir / "instances.toml") << "[path]\nfile = \"circle.csv\"\n"
                                        << "[[butterfly_instance]]\nname = \"red\"\n"
                                        << "path = \"scene\"\n";
  const std::string simulate = "simulate --summary --scene " + (dir / "instances.toml").string();
  const CommandResult instance = run_papilio(simulate);
  EXPECT_EQ(instance.exit_code, 2) << instance.err;
  EXPECT_NE(instance.err.find("'red': "), std::string::npos) << instance.err;
  EXPECT_NE(instance.err.find("cm from the guide"), std::string::npos) << instance.err;
  EXPECT_EQ(run_papilio(simulate + " --quiet --allow-misses").exit_code, 0);
}

// A wall 2 m wide and 1.5 m tall across the path, as an OBJ box.
void write_wall(const fs::path& file) {
  std::ofstream obj(file);
  obj << "o wall\n";
  for (int k = 0; k < 8; ++k)
    obj << "v " << (k & 1 ? 1.0 : -1.0) << " " << (k & 2 ? 1.5 : -1.0) << " " << (k & 4 ? 3.1 : 2.9)
        << "\n";
  for (const char* face : {"1 3 2", "2 3 4", "5 6 7", "6 8 7", "1 2 5", "2 6 5", "3 7 4", "4 7 8",
                           "1 5 3", "3 5 7", "2 4 6", "4 8 6"})
    obj << "f " << face << "\n";
}

TEST(PlanCommand, AWaypointInsideTheSetNearItOrBelowTheGroundIsExitTwo) {
  const fs::path dir = fresh_folder("cli", "plan_set");
  write_wall(dir / "wall.obj");
  struct Case {
    const char* waypoint;
    std::vector<const char*> said;
  };
  const std::vector<Case> cases = {
      {"[0.0, 0.0, 3.0]", {"waypoint 1 at [0, 0, 3] m is inside 'wall'", "nearest free point"}},
      // its reach (5.77 cm) 5 mm from the wall's face
      {"[0.0, 0.0, 2.8373]", {"waypoint 1 at [0, 0, 2.84] m is", "from 'wall'", "nearest free"}},
      {"[3.0, -0.0, 3.0]\n[[path.waypoint]]\nposition_m = [3.0, -5.0, 6.0]",
       {"waypoint 2", "ground"}},
  };
  for (const Case& c : cases) {
    std::ofstream(dir / "scene.toml") << "[set]\nfile = \"wall.obj\"\n[[path.waypoint]]\n"
                                      << "position_m = " << c.waypoint << "\n";
    const CommandResult r = run_papilio("plan --scene " + (dir / "scene.toml").string() +
                                        " --out " + (dir / "c.csv").string());
    EXPECT_EQ(r.exit_code, 2) << c.waypoint << r.err;
    for (const char* part : c.said)
      EXPECT_NE(r.err.find(part), std::string::npos) << part << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "c.csv"));
  }
  // Straight at the wall: routed round it, and the detour reported.
  std::ofstream(dir / "scene.toml") << "[set]\nfile = \"wall.obj\"\n[[path.waypoint]]\n"
                                    << "position_m = [0.0, 0.0, 6.0]\n";
  const CommandResult routed = run_papilio("plan --scene " + (dir / "scene.toml").string() +
                                           " --json --out " + (dir / "c.csv").string());
  ASSERT_EQ(routed.exit_code, 0) << routed.err;
  const auto j = nlohmann::json::parse(routed.out);
  EXPECT_EQ(j["legs_routed"], 1);
  EXPECT_GT(j["route_length_m"].get<double>(), j["straight_length_m"].get<double>());
  EXPECT_FALSE(j["route_points"].empty());
  ASSERT_EQ(j["waypoints"].size(), 1u);  // the user's only
  EXPECT_EQ(j["waypoints"][0]["index"], 1);
  EXPECT_LT(j["waypoints"][0]["miss_m"].get<double>(), 0.05);
  // Round its end, clear: planned.
  std::ofstream(dir / "scene.toml") << "[set]\nfile = \"wall.obj\"\n[[path.waypoint]]\n"
                                    << "position_m = [1.6, 0.0, 2.0]\n[[path.waypoint]]\n"
                                    << "position_m = [2.0, 0.0, 6.0]\n";
  const CommandResult beside = run_papilio("plan --scene " + (dir / "scene.toml").string() +
                                           " --out " + (dir / "c.csv").string());
  EXPECT_EQ(beside.exit_code, 0) << beside.err;
  // A guide through it is refused, not bent: the time and the node.
  {
    std::ofstream csv(dir / "guide.csv");
    csv << "t,x,y,z\n";
    for (int i = 0; i <= 30; ++i) csv << 0.1 * i << ",0,0," << 0.2 * i << "\n";
  }
  std::ofstream(dir / "guided.toml")
      << "[set]\nfile = \"wall.obj\"\n[path]\nfile = \"guide.csv\"\n";
  const CommandResult guided = run_papilio("plan --scene " + (dir / "guided.toml").string() +
                                           " --out " + (dir / "c.csv").string());
  EXPECT_EQ(guided.exit_code, 2) << guided.err;
  EXPECT_NE(guided.err.find("the guide at t = "), std::string::npos) << guided.err;
  EXPECT_NE(guided.err.find("'wall'"), std::string::npos) << guided.err;
  // A flock on the path through it flies round it, its path routed once for
  // all its members (Cast.MembersOnTheScenesSharedPath... measures that); an
  // instance on a waypoint inside it is held to the set by name.
  const std::string set_and_path =
      "[set]\nfile = \"wall.obj\"\n[[path.waypoint]]\nposition_m = [0.0, 0.0, 6.0]\n";
  std::ofstream(dir / "flock.toml") << set_and_path << "[flock]\ncount = 3\n";
  const CommandResult flock =
      run_papilio("simulate --summary --scene " + (dir / "flock.toml").string());
  EXPECT_EQ(flock.exit_code, 0) << flock.err;
  std::ofstream(dir / "instance.toml")
      << "[set]\nfile = \"wall.obj\"\n[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\n"
      << "[[butterfly_instance]]\nname = \"red\"\npath = \"scene\"\n";
  const CommandResult instance =
      run_papilio("simulate --summary --scene " + (dir / "instance.toml").string());
  EXPECT_EQ(instance.exit_code, 2) << instance.err;
  EXPECT_NE(instance.err.find("'red': "), std::string::npos) << instance.err;
  EXPECT_NE(instance.err.find("is inside 'wall'"), std::string::npos) << instance.err;
}

// README's "Round the set": the worked scene threads its fence's gap.
TEST(PlanCommand, TheWorkedFenceSceneThreadsItsGap) {
  const fs::path dir = fresh_folder("cli", "plan_fence");
  const CommandResult r =
      run_papilio("plan --json --scene " + std::string(PAPILIO_SOURCE_DIR) +
                  "/docs/scenes/fence_gap.toml --out " + (dir / "c.csv").string() +
                  " --trajectory " + (dir / "t.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["legs_routed"], 1);
  // Where the flight crosses the fence's middle (z = 3.05), it is in the gap.
  std::ifstream csv(dir / "t.csv");
  std::string line;
  std::getline(csv, line);
  const auto column = [&](const std::string& name) {
    std::istringstream h(line);
    std::string c;
    for (int i = 0; std::getline(h, c, ','); ++i)
      if (c == name) return i;
    return -1;
  };
  const int xc = column("x"), zc = column("z");
  ASSERT_GE(xc, 0) << line;
  ASSERT_GE(zc, 0) << line;
  bool crossed = false;
  while (std::getline(csv, line) && !crossed) {
    std::vector<double> v;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) v.push_back(std::stod(c));
    if (v[static_cast<std::size_t>(zc)] < 3.05) continue;
    crossed = true;
    EXPECT_LT(std::abs(v[static_cast<std::size_t>(xc)]), 0.15) << line;
  }
  EXPECT_TRUE(crossed);
}

TEST(PlanCommand, AReplayThatMeetsTheGroundIsReportedNotChanged) {
  // The paper's flight sinks 3 m over 20 s: with the ground at -1 m it meets it.
  const CommandResult low = run_papilio("simulate --summary --set environment.ground_height_m=-1");
  ASSERT_EQ(low.exit_code, 0) << low.err;
  const auto j = nlohmann::json::parse(low.out);
  ASSERT_TRUE(j["first_contact_s"].is_number()) << low.out;
  EXPECT_GT(j["first_contact_s"].get<double>(), 0.0);
  EXPECT_EQ(j["first_contact_surface"], "ground");
  EXPECT_DOUBLE_EQ(j["first_contact_point_m"][1].get<double>(), -1.0);
  EXPECT_NE(low.err.find("warning: the flight meets the ground at t = "), std::string::npos)
      << low.err;
  // The flight itself is the paper's either way.
  const CommandResult deep = run_papilio("simulate --summary");
  ASSERT_EQ(deep.exit_code, 0);
  const auto k = nlohmann::json::parse(deep.out);
  EXPECT_TRUE(k["first_contact_s"].is_null());
  EXPECT_EQ(j["final"], k["final"]);
  EXPECT_EQ(deep.err, "");
}

TEST(PlanCommand, EveryOutputIsCheckedBeforePlanningAndWrittenAllOrNone) {
  const fs::path dir = fresh_folder("cli", "plan_outputs");
  std::ofstream(dir / "scene.toml") << kHoverScene;
  fs::create_directories(dir / "p.png");
  fs::create_directories(dir / "t.csv");
  const std::string scene = "plan --scene " + (dir / "scene.toml").string();
  struct Case {
    std::string args, says;
  } cases[] = {
      {" --out " + (dir / "c.csv").string() + " --plot " + (dir / "p.png").string(), "--plot"},
      {" --out " + (dir / "c.csv").string() + " --trajectory " + (dir / "t.csv").string(),
       "--trajectory"},
      {" --out " + (dir / "t.csv").string(), "--out"},
  };
  for (const Case& c : cases) {
    const CommandResult r = run_papilio(scene + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("is an existing folder"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("planned"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "c.csv")) << c.args;
  }
  // No temporary file is left beside any output.
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
}

TEST(PlanCommand, ATrajectoryIsBoundedAndThinnedByStride) {
  const fs::path dir = fresh_folder("cli", "plan_stride");
  std::ofstream(dir / "scene.toml") << kHoverScene;
  // A flight of about 6 s at 12,000 steps a second is ~72,000 samples.
  const std::string plan = "plan --scene " + (dir / "scene.toml").string() + " --out " +
                           (dir / "c.csv").string() + " --trajectory " + (dir / "t.csv").string();
  const CommandResult all = run_papilio(plan + " --quiet");
  ASSERT_EQ(all.exit_code, 0) << all.err;
  const std::string every = file_text(dir / "t.csv");
  const CommandResult thinned = run_papilio(plan + " --quiet --stride 100");
  ASSERT_EQ(thinned.exit_code, 0) << thinned.err;
  const std::string hundredth = file_text(dir / "t.csv");
  const auto lines = [](const std::string& text) {
    return static_cast<double>(std::count(text.begin(), text.end(), '\n'));
  };
  EXPECT_NEAR(lines(every) / lines(hundredth), 100.0, 2.0);
  // At a microsecond a step the same flight is ~6 million samples: refused,
  // with nothing written.
  const CommandResult refused = run_papilio(
      "plan --scene " + (dir / "scene.toml").string() + " --set simulation.time_step_s=1e-6" +
      " --out " + (dir / "c2.csv").string() + " --trajectory " + (dir / "t2.csv").string());
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("--stride"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "c2.csv"));
}

}  // namespace
}  // namespace papilio::testing
