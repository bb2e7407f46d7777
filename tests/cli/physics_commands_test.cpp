// The physics commands from the outside: output formats, exit codes, messages.
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return fresh_folder("cli", name) / name; }

TEST(SimulateCommand, SummaryIsJsonWithTheDocumentedKeys) {
  const CommandResult r = run_papilio("simulate --summary");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["mean_forward_speed_m_s"].get<double>(), 3.40, 0.03);
  EXPECT_NEAR(j["mean_climb_rate_m_s"].get<double>(), 0.0, 0.01);
  EXPECT_LT(j["min_y_m"].get<double>(), -1.0);
  for (const char* k : {"t", "y", "z", "vy", "vz"}) EXPECT_TRUE(j["final"].contains(k)) << k;
  EXPECT_NEAR(j["final"]["t"].get<double>(), 20.0, 1e-9);
}

TEST(SimulateCommand, WritesCsvWithTheDocumentedColumns) {
  const fs::path out = scratch("traj.csv");
  const CommandResult r = run_papilio("simulate --stride 120 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  std::string header, first, line;
  std::getline(in, header);
  std::getline(in, first);
  int rows = 1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(header, "t,y,z,vy,vz,theta,omega,phi,fy,fz,x,vx,heading,bank,fx");
  EXPECT_EQ(first.substr(0, 8), "0,0,0,0,");
  EXPECT_EQ(rows, 240000 / 120 + 1);
}

TEST(SimulateCommand, WritesJsonColumns) {
  const fs::path out = scratch("traj.json");
  ASSERT_EQ(run_papilio("simulate --stride 1200 --out " + out.string()).exit_code, 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["columns"]["t"].size(), 201u);
  EXPECT_NEAR(j["columns"]["t"].back().get<double>(), 20.0, 1e-9);
}

TEST(SimulateCommand, GravityZeroViaSetClimbs) {
  const CommandResult r = run_papilio("simulate --summary --set air.gravity_m_s2=0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["final"]["y"].get<double>(), 10.0);
}

TEST(AnalyzeCommand, MaxSpeedJsonForBothBodyAreas) {
  CommandResult r = run_papilio("analyze max-speed --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["sweep_max_speed_m_s"].get<double>(), 4.38, 0.01);
  EXPECT_NEAR(j["closed_form_max_speed_m_s"].get<double>(), 4.38, 0.01);
  r = run_papilio("analyze max-speed --json --set butterfly.body_area_m2=1.53e-4");
  j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["sweep_max_speed_m_s"].get<double>(), 3.80, 0.01);
}

TEST(AnalyzeCommand, ShapesNameTheBestShapes) {
  const CommandResult r = run_papilio("analyze shapes --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["best_speed_efficiency"], "widening");
  EXPECT_EQ(j["best_torque_efficiency"], "narrowing");
  EXPECT_NEAR(j["shapes"][1]["force_per_alpha_vw2"].get<double>(), 1.0 / 8, 1e-10);
  const CommandResult text = run_papilio("analyze shapes");
  EXPECT_NE(text.out.find("1/24"), std::string::npos) << text.out;
}

TEST(AnalyzeCommand, ForcesCsvCoversBothStrokesAndTheGivenSpeeds) {
  const CommandResult r = run_papilio("analyze forces --vz 0,2,4 --phi-step-deg 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "vz_m_s,stroke,phi_deg,fy_n,fz_n");
  int rows = 0, down = 0;
  while (std::getline(in, line)) ++rows, down += line.find(",down,") != std::string::npos;
  EXPECT_EQ(rows, 3 * 2 * 19);
  EXPECT_EQ(down, 3 * 19);
}

TEST(TrimCommand, JsonReportsAngleAndResidual) {
  const CommandResult r = run_papilio("trim --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["phi_up_deg"].get<double>(), 12.77, 0.02);
  EXPECT_LT(std::abs(j["residual_mean_climb_rate_m_s"].get<double>()), 1e-4);
}

TEST(TrimCommand, NoLevelFlightIsAClearBadInputError) {
  const CommandResult r = run_papilio("trim --set butterfly.mass_kg=5e-3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no phi_up in [0, 45] deg gives level flight"), std::string::npos) << r.err;
}

struct BadInput {
  std::string args;
  std::string message;  // a piece the error must contain
  friend void PrintTo(const BadInput& b, std::ostream* os) { *os << "papilio " << b.args; }
};

class BadInputExitsTwo : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputExitsTwo, WithAMessageNamingTheKey) {
  const CommandResult r = run_papilio(GetParam().args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().message), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    SceneErrors, BadInputExitsTwo,
    ::testing::Values(
        BadInput{"simulate --set butterfly.mas_kg=1", "did you mean 'butterfly.mass_kg'"},
        BadInput{"simulate --set butterfly.mass_kg=abc", "butterfly.mass_kg"},
        BadInput{"simulate --set butterfly.mass_kg=-1", "butterfly.mass_kg"},
        BadInput{"simulate --set butterfly.mass_kg=nan", "butterfly.mass_kg"},
        BadInput{"simulate --set butterfly.wing_length_m=0", "butterfly.wing_length_m"},
        BadInput{"simulate --set stroke.frequency_hz=-10", "stroke.frequency_hz"},
        BadInput{"simulate --set simulation.time_step_s=0", "simulation.time_step_s"},
        BadInput{"simulate --set simulation.time_step_s=0.0003", "whole number of steps"},
        BadInput{"simulate --set butterfly.wing_shape=oval", "butterfly.wing_shape"},
        BadInput{"simulate --scene /nonexistent.toml", "/nonexistent.toml"},
        BadInput{"simulate --set butterfly.mass_kg=1e-300 --summary", "non-finite at step"},
        BadInput{"simulate --out x.txt", "must be .csv or .json"},
        BadInput{"simulate --no-such-option", "no-such-option"},
        BadInput{"analyze forces --vz nan", "--vz 'nan'"},
        BadInput{"analyze forces --vz inf", "--vz 'inf'"},
        BadInput{"analyze forces --vz 0,,2", "--vz ''"},
        BadInput{"simulate --set air.wind_m_s=[0,0,200]", "within +-100 m/s"},
        BadInput{"simulate --set air.wind_m_s=[0,0]", "air.wind_m_s"},
        BadInput{"simulate --set air.gusts=[{start_s=1,duration_s=0,peak_m_s=[0,1,0]}]",
                 "duration_s = (0, 1e4]"},
        BadInput{"simulate --set air.gusts=[{start_s=1,duration_s=1,peak_m_s=[0,1,0],x=1}]",
                 "and nothing else"},
        BadInput{"simulate --set air.turbulence_m_s=-1", "air.turbulence_m_s"},
        BadInput{"simulate --set air.turbulence_scale_m=0", "air.turbulence_scale_m"},
        BadInput{"simulate --set air.turbulence_seed=-3", "air.turbulence_seed"},
        BadInput{"simulate --set air.wind_file=/nonexistent/wind.csv", "/nonexistent/wind.csv"},
        BadInput{"simulate --set flock.count=10001", "flock.count"},
        BadInput{"simulate --set flock.size_range=[1.2,0.9]", "0.2 <= lo <= hi <= 5"},
        BadInput{"simulate --set flock.phase_range=[0,2]", "flock.phase_range"},
        BadInput{"simulate --set flock.scatter_m=[-1,0,0]", "flock.scatter_m"},
        BadInput{"simulate --set flock.count=3 --out x.csv", "fly one butterfly so far"},
        BadInput{"export --set flock.count=400 --format glb --out x.glb",
                 "a flock's export holds at most 200000 keys"},
        BadInput{"simulate --set flock.count=10000 --set simulation.duration_s=1000",
                 "at most 1e10 steps in all"},
        BadInput{"simulate --set flock.count=2 --set flock.frequency_range_hz=[2,2.1]",
                 "flock.size_range and flock.frequency_range_hz"},
        BadInput{"simulate --stride 0 --out x.csv", "--stride"},
        BadInput{"simulate --set simulation.duration_s=1000 --out x.csv", "with --stride N"}));

// The schedule format, written by hand for the paper's flight (20 s: 401 rows).
std::string papers_schedule_csv() {
  std::ostringstream s;
  s << "t_start_s,t_end_s,stroke,phi_deg,bank_deg\n";
  for (int k = 0; k <= 400; ++k) {
    s << (k == 0 ? 0.0 : (2 * k - 1) / 40.0) << ',' << (k == 400 ? 20.0 : (2 * k + 1) / 40.0) << ','
      << (k % 2 == 0 ? "up,12.77" : "down,0") << ",0\n";
  }
  return s.str();
}

TEST(SimulateCommand, ReplayingThePapersScheduleEqualsSimulateBitForBit) {
  const fs::path controls = scratch("paper_controls.csv");
  std::ofstream(controls) << papers_schedule_csv();
  const fs::path plain = scratch("plain.csv"), replayed = fs::path(plain).replace_filename("r.csv");
  ASSERT_EQ(run_papilio("simulate --quiet --out " + plain.string()).exit_code, 0);
  const CommandResult r = run_papilio("simulate --quiet --controls " + controls.string() +
                                      " --out " + replayed.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string a = file_text(plain), b = file_text(replayed);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b) << "the replayed trajectory differs from simulate's";
}

// A wind file beside its scene (found relative to it) flies as the same
// wind given as a constant; and any wind changes the flight.
TEST(SimulateCommand, AWindFileBesideTheSceneIsTheWindItHolds) {
  const fs::path scene = scratch("windy/scene.toml");
  fs::create_directories(scene.parent_path());
  std::ofstream(scene.parent_path() / "wind.csv") << "t,x,y,z\n0,0,0.2,-1\n20,0,0.2,-1\n";
  std::ofstream(scene) << "[air]\nwind_file = \"wind.csv\"\n";
  const CommandResult from_file = run_papilio("simulate --summary --scene " + scene.string());
  const CommandResult constant = run_papilio("simulate --summary --set 'air.wind_m_s=[0,0.2,-1]'");
  const CommandResult still = run_papilio("simulate --summary");
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  ASSERT_EQ(constant.exit_code, 0) << constant.err;
  EXPECT_EQ(from_file.out, constant.out);
  EXPECT_NE(constant.out, still.out);
}

// butterfly.wing_shape = "mesh": the model's own wings, beside the paper's
// three in `analyze shapes`, and the planform the flight and trim then use.
TEST(AnalyzeCommand, TheMeshPlanformStandsBesideThePapersShapes) {
  const CommandResult r = run_papilio("analyze shapes --json --set butterfly.wing_shape=mesh");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["shapes"].size(), 4u);
  const auto& mesh = j["shapes"][3];
  EXPECT_EQ(mesh["shape"], "mesh");
  EXPECT_TRUE(mesh["paper_force_per_alpha_vw2"].is_null());
  // The default asset's wing: 55 mm long, 16.4 cm² (WingPlanformGLTest checks
  // the area against a render), its S2 between the narrowing and widening triangles'.
  EXPECT_NEAR(mesh["wing_length_m"].get<double>(), 0.055, 1e-4);
  EXPECT_NEAR(mesh["area_m2"].get<double>(), 16.4e-4, 0.2e-4);
  EXPECT_GT(mesh["s2_m4"].get<double>(), j["shapes"][0]["s2_m4"].get<double>());
  EXPECT_LT(mesh["s2_m4"].get<double>(), j["shapes"][1]["s2_m4"].get<double>());
  // analyze forces and max-speed take the same planform (not an empty one).
  const CommandResult speed =
      run_papilio("analyze max-speed --json --set butterfly.wing_shape=mesh");
  ASSERT_EQ(speed.exit_code, 0) << speed.err;
  // Less force per tip speed than the paper's wing: a lower top speed, not none.
  const double top = nlohmann::json::parse(speed.out)["closed_form_max_speed_m_s"].get<double>();
  EXPECT_GT(top, 3.0);
  EXPECT_LT(top, 4.38);
  // Its own level flight: a different tilt from the paper's widening wing.
  const CommandResult trim = run_papilio("trim --json --set butterfly.wing_shape=mesh");
  ASSERT_EQ(trim.exit_code, 0) << trim.err;
  const double phi = nlohmann::json::parse(trim.out)["phi_up_deg"].get<double>();
  EXPECT_GT(std::abs(phi - 12.77), 1.0) << phi;
}

// docs/cameras-and-look.md's worked scene: the mesh planform at its trimmed
// tilt flies level ("level": MODEL.md §7, within 1 cm/s over 10-20 s).
TEST(SimulateCommand, TheWorkedOwnWingsSceneFliesLevel) {
  const CommandResult r =
      run_papilio("simulate --summary --scene " PAPILIO_SOURCE_DIR "/docs/scenes/own_wings.toml");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["mean_climb_rate_m_s"].get<double>(), 0.0, 0.01);
  EXPECT_NEAR(j["mean_forward_speed_m_s"].get<double>(), 3.14, 0.01);
}

// --set flock.count on the default scene: that many butterflies, each trimmed
// level for its own size, and the same flock from the same seed.
TEST(SimulateCommand, AFlockOnTheDefaultSceneFliesLevelEachAtItsOwnSize) {
  const CommandResult r = run_papilio("simulate --summary --set flock.count=12");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["members"].size(), 12u);
  double smallest = 10, largest = 0;
  for (const auto& m : j["members"]) {
    EXPECT_LT(std::abs(m["mean_climb_rate_m_s"].get<double>()), 0.01);  // level: MODEL.md §7
    smallest = std::min(smallest, m["size"].get<double>());
    largest = std::max(largest, m["size"].get<double>());
  }
  EXPECT_GT(largest - smallest, 0.05) << "the sizes vary";
  EXPECT_EQ(run_papilio("simulate --summary --set flock.count=12").out, r.out);
}

// A cruiser is the model's flight for its parameters, as the paper's is: one
// whose reach touches the ground is reported, each member on its own, and
// warned of once, not refused. From rest each sinks: with the ground 20 cm
// below the starts every one touches; 1 km below, none does.
TEST(SimulateCommand, AFlocksCruisersThatTouchTheGroundAreEachReported) {
  const std::string flock =
      "simulate --summary --set flock.count=3 --set flock.scatter_m=[0.3,0.1,0.3] "
      "--set environment.ground_height_m=";
  const CommandResult low = run_papilio(flock + "-0.2");
  ASSERT_EQ(low.exit_code, 0) << low.err;
  const auto j = nlohmann::json::parse(low.out);
  ASSERT_EQ(j["members"].size(), 3u);
  for (const auto& m : j["members"]) {
    ASSERT_FALSE(m["first_contact_s"].is_null()) << m.dump();
    EXPECT_GT(m["first_contact_s"].get<double>(), 0.0);
    EXPECT_LT(m["first_contact_s"].get<double>(), 1.0);
    EXPECT_EQ(m["first_contact_surface"], "ground");
    EXPECT_NEAR(m["first_contact_point_m"][1].get<double>(), -0.2, 1e-6);
  }
  const std::size_t warning = low.err.find("papilio: warning: 'flock_");
  EXPECT_NE(warning, std::string::npos) << low.err;
  EXPECT_NE(low.err.find("2 other cruisers touch"), std::string::npos) << low.err;
  EXPECT_EQ(low.err.find("papilio: warning:", warning + 1), std::string::npos) << low.err;

  const CommandResult deep = run_papilio(flock + "-1000");
  ASSERT_EQ(deep.exit_code, 0) << deep.err;
  const auto none = nlohmann::json::parse(deep.out);
  ASSERT_EQ(none.at("members").size(), 3u);
  for (const auto& m : none.at("members")) EXPECT_TRUE(m["first_contact_s"].is_null()) << m.dump();
  EXPECT_EQ(deep.err.find("warning:"), std::string::npos) << deep.err;
}

// plan takes one butterfly so far: a flock on a scene with a path is refused.
TEST(PlanCommand, AFlockIsRefusedNamingFlockCount) {
  const fs::path scene = scratch("flock_path/scene.toml");
  fs::create_directories(scene.parent_path());
  std::ofstream(scene) << "[flock]\ncount = 3\n[[path.waypoint]]\nposition_m = [0, 0, 6]\n";
  const CommandResult r = run_papilio("plan --scene " + scene.string() + " --out " +
                                      (scene.parent_path() / "c.csv").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.err.find(
          "flock.count = 3: `papilio simulate`, `render` and `export` fly a flock; plan takes one"),
      std::string::npos)
      << r.err;
}

// simulate reports a group: instances cruising or planned, and how close they came.
TEST(SimulateCommand, AGroupOnPathsReportsEachMemberAndTheClosestPair) {
  const fs::path scene = scratch("group_simulate/scene.toml");
  fs::create_directories(scene.parent_path());
  std::ofstream(scene) << "[flock]\nseparation_m = 0.25\n"
                          "[[path.waypoint]]\nposition_m = [0, 0.2, 4]\n"
                          "[[butterfly_instance]]\nname = \"a\"\npath = \"scene\"\n"
                          "[[butterfly_instance]]\nname = \"b\"\nstart_m = [0.4, 0, 0]\n"
                          "path = \"scene\"\n"
                          "[[butterfly_instance]]\nname = \"c\"\nstart_m = [-3, 0, 0]\n";
  const CommandResult r = run_papilio("simulate --summary --scene " + scene.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["members"].size(), 3u);
  EXPECT_EQ(j["members"][1]["name"], "b");
  // b flies the path shifted by its start: it ends past (0.4, 0.2, 4).
  EXPECT_NEAR(j["members"][1]["end_m"][0].get<double>(), 0.4, 0.05);
  EXPECT_GT(j["members"][1]["end_m"][2].get<double>(), 4.0);
  EXPECT_EQ(j["separation_m"], 0.25);
  EXPECT_GE(j["closest_m"].get<double>(), 0.25);  // a and b fly 0.4 m apart
  EXPECT_LE(j["closest_m"].get<double>(), 0.45);
  EXPECT_EQ(j["bent"], 0);
}

// docs/flocks.md' worked group scenes fly and keep apart.
TEST(SimulateCommand, TheWorkedGroupScenesKeepApart) {
  for (const std::string scene : {"flock_path.toml", "crossing.toml"}) {
    const CommandResult r =
        run_papilio("simulate --summary --scene " PAPILIO_SOURCE_DIR "/docs/scenes/" + scene);
    ASSERT_EQ(r.exit_code, 0) << scene << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_GE(j["closest_m"].get<double>(), j["separation_m"].get<double>()) << scene;
  }
}

// docs/wind.md's worked scene flies, its series found beside it.
TEST(SimulateCommand, TheWorkedWindySceneFlies) {
  const CommandResult windy =
      run_papilio("simulate --summary --scene " PAPILIO_SOURCE_DIR "/docs/scenes/windy.toml");
  ASSERT_EQ(windy.exit_code, 0) << windy.err;
  EXPECT_NE(windy.out, run_papilio("simulate --summary").out);
}

TEST(SimulateCommand, ABadScheduleIsExitTwoNamingTheFileAndLine) {
  const fs::path controls = scratch("bad_controls.csv");
  std::ofstream(controls) << "t_start_s,t_end_s,stroke,phi_deg,bank_deg\n0,0.025,up,12.77,0\n"
                             "0.025,0.075,up,0,0\n";
  const CommandResult r = run_papilio("simulate --summary --controls " + controls.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(controls.string() + ":3: stroke of half-stroke 1 must be 'down'"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(SceneFileErrors, MalformedFileExitsTwoWithLineAndColumn) {
  const fs::path scene = scratch("bad.toml");
  std::ofstream(scene) << "[air]\ndensity_kg_m3 = [1.28\n";
  const CommandResult r = run_papilio("simulate --scene " + scene.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(scene.string() + ":2:"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace papilio::testing

namespace papilio::testing {
namespace {

// Hostile scene input: each is exit 2 with a message, never a crash or a hang.
TEST(HostileSceneInput, DeepHeadersLongLinesFifosAndHugeCountsAreExitTwo) {
  const auto dir = fresh_folder("hostile", "scene");
  const auto deep = dir / "deep.toml";
  std::ofstream(deep) << "[" << [] {
    std::string s;
    for (int i = 0; i < 35000; ++i) s += "a.";
    return s;
  }() << "b]\n";
  const auto empty_section = dir / "rendr.toml";
  std::ofstream(empty_section) << "[rendr]\n";
  const auto fifo = dir / "scene.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"simulate --summary --scene " + deep.string(), "scene lines are at most 4096"},
      {"simulate --summary --scene " + empty_section.string(), "unknown section [rendr]"},
      {"simulate --summary --scene " + fifo.string(), "not a regular file"},
      {"simulate --summary --scene /dev/zero", "not a regular file"},
      {"simulate --summary --set 'render.fps=24\n[x]\ny=1'", "line break"},
      {"simulate --summary --set simulation.duration_s=1e19 --set simulation.time_step_s=1",
       "at most 1e+09"},
      {"simulate --summary --set simulation.duration_s=1e-300 --set simulation.time_step_s=1e-310",
       "at most 1e+09"},
      {"simulate --summary --set butterfly.mass_kg=" + std::string(120000, '9'), "bytes)"},
  };
  for (const auto& [args, message] : cases) {
    const CommandResult r = run_papilio(args);
    EXPECT_EQ(r.exit_code, 2) << args.substr(0, 200) << "\n" << r.err.substr(0, 300);
    EXPECT_NE(r.err.find(message), std::string::npos) << args.substr(0, 200) << "\n"
                                                      << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 1000u) << "the message echoes the whole input";
  }
}

TEST(EnvironmentFailure, AFileTooLargeForTheDiskIsExitOneNamedNotAnInternalError) {
  const auto dir = fresh_folder("hostile", "fsize");
  // ulimit -f 1: writes past 1 KB fail with EFBIG, as a full disk fails with ENOSPC.
  const CommandResult r = run_command(
      "bash -c 'trap \"\" XFSZ; ulimit -f 1; exec " + std::string(PAPILIO_BINARY_DIR) +
      "/papilio simulate --set simulation.duration_s=1 --out " + (dir / "t.csv").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("papilio: error: writing"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
  std::size_t left = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++left;
  EXPECT_EQ(left, 0u) << "a temporary file was left behind";
}

}  // namespace
}  // namespace papilio::testing
