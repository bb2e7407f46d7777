// A group on paths keeps apart on every rendered frame (docs/flocks.md):
// measured on the --sidecar's body transforms, the frames the render shows.
#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "io/export/gltf_writer.h"
#include "io/image/image_decode.h"
#include "io/model/model_import.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

using Centre = std::array<double, 3>;

// Every frame's body centre of every butterfly, from a --sidecar clip file.
std::vector<std::vector<Centre>> render_centres(const fs::path& dir, const std::string& scene) {
  std::ofstream(dir / "scene.toml") << scene;
  const CommandResult r =
      run_papilio("render --scene " + (dir / "scene.toml").string() +
                  " --size 64x36 --quiet --sidecar clip --output " + (dir / "f_####.png").string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir / "f_clip.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  std::vector<std::vector<Centre>> frames;
  for (const auto& frame : j["frames"]) {
    std::vector<Centre> centres;
    for (const auto& b : frame["butterflies"]) {
      const auto& m = b["body_to_world"];  // rows: the translation is column 3
      centres.push_back({m[0][3].get<double>(), m[1][3].get<double>(), m[2][3].get<double>()});
    }
    frames.push_back(std::move(centres));
  }
  return frames;
}

double distance(const Centre& a, const Centre& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}

double closest_pair(const std::vector<std::vector<Centre>>& frames) {
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& f : frames)
    for (std::size_t a = 0; a < f.size(); ++a)
      for (std::size_t b = a + 1; b < f.size(); ++b)
        closest = std::min(closest, distance(f[a], f[b]));
  return closest;
}

double closest_to(const std::vector<std::vector<Centre>>& frames, std::size_t member,
                  const Centre& point) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& f : frames) d = std::min(d, distance(f[member], point));
  return d;
}

TEST(GroupFlightGLTest, AFlockOnTheScenesPathKeepsApartOnEveryFrame) {
  const fs::path dir = fresh_folder("group_flight", "flock");
  const auto frames = render_centres(dir,
                                     "[flock]\ncount = 8\nseparation_m = 0.3\n"
                                     "scatter_m = [0.8, 0.2, 0.8]\n"
                                     "[[path.waypoint]]\nposition_m = [0.0, 0.3, 4.0]\n"
                                     "[[path.waypoint]]\nposition_m = [2.0, 0.3, 7.0]\n");
  ASSERT_GT(frames.size(), 200u);
  ASSERT_EQ(frames[0].size(), 8u);
  EXPECT_GE(closest_pair(frames), 0.3);
  // Each flies the path shifted by its own start: through its last waypoint
  // within the planner's 5 cm (at 60 fps a frame is ~3 cm of flight).
  for (std::size_t m = 0; m < 8; ++m) {
    const Centre& s = frames[0][m];
    EXPECT_LT(closest_to(frames, m, {s[0] + 2.0, s[1] + 0.3, s[2] + 7.0}), 0.05 + 0.02) << m;
  }
}

TEST(GroupFlightGLTest, InstancesOnTheScenesPathFlyItOnOneClock) {
  // b beats at 6 Hz: timed by its own limits it would fly the path slower
  // than a, and fall behind for good (measured 0.42 m, still 0.36 m at the
  // end). On the shared clock it lags while speeding up (its lift to spare is
  // small: 0.21 m measured), then draws level, 0.5 m to a's side.
  const auto frames = render_centres(
      fresh_folder("group_flight", "one_clock"),
      "[path]\ncruise_speed_m_s = 2.5\n[[path.waypoint]]\nposition_m = [0, 0, 8]\n"
      "[[butterfly_instance]]\nname = \"a\"\npath = \"scene\"\n"
      "[[butterfly_instance]]\nname = \"b\"\nstart_m = [0.5, 0, 0]\nfrequency_hz = 6\n"
      "path = \"scene\"\n");
  ASSERT_GT(frames.size(), 200u);
  double worst = 0, worst_last_second = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double behind = std::abs(frames[i][1][2] - frames[i][0][2]);
    worst = std::max(worst, behind);
    if (i + 60 >= frames.size()) worst_last_second = std::max(worst_last_second, behind);
  }
  EXPECT_LT(worst, 0.3);
  EXPECT_LT(worst_last_second, 0.03);  // the beats' own sway and tracking
}

constexpr const char* kCrossing = R"(
[[butterfly_instance]]
name = "north"
[butterfly_instance.path]
[[butterfly_instance.path.waypoint]]
position_m = [0.0, 0.0, 4.0]
[[butterfly_instance.path.waypoint]]
position_m = [0.0, 0.0, 8.0]
[[butterfly_instance]]
name = "west"
start_m = [4.0, 0.0, 4.0]
heading_deg = -90
[butterfly_instance.path]
[[butterfly_instance.path.waypoint]]
position_m = [0.0, 0.0, 4.0]
[[butterfly_instance.path.waypoint]]
position_m = [-4.0, 0.0, 4.0]
)";

TEST(GroupFlightGLTest, InstancesOnCrossingPathsMeetWithoutASeparation) {
  const auto frames = render_centres(fresh_folder("group_flight", "crossing_free"), kCrossing);
  EXPECT_LT(closest_pair(frames), 0.1);  // so the test below can fail
}

TEST(GroupFlightGLTest, InstancesOnCrossingPathsGiveWayAndStillReachTheirEnds) {
  const auto frames = render_centres(fresh_folder("group_flight", "crossing"),
                                     std::string("[flock]\nseparation_m = 0.25\n") + kCrossing);
  EXPECT_GE(closest_pair(frames), 0.25);
  EXPECT_LT(closest_to(frames, 0, {0, 0, 8}), 0.07);
  EXPECT_LT(closest_to(frames, 1, {-4, 0, 4}), 0.07);
}

// The bundled butterfly with every material red (the texture times red) and
// its root turned 90° about +y: another model file with the same node names.
fs::path red_butterfly(const fs::path& dir) {
  scene::Model m = io::load_model(PAPILIO_SOURCE_DIR "/assets/butterfly.glb");
  for (scene::Material& material : m.materials) material.base_color = {1.0f, 0.0f, 0.0f, 1.0f};
  for (scene::ModelNode& node : m.nodes)
    if (node.parent < 0)
      node.local_transform = glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), glm::vec3(0, 1, 0)) *
                             node.local_transform;
  const fs::path file = dir / "red.glb";
  io::write_gltf(m, file, io::GltfFormat::glb);
  return file;
}

// Opaque and clearly red pixels (the bundled butterfly has no red: yellow,
// black, blue) in the image's left and right halves.
struct Halves {
  int opaque[2] = {0, 0};
  int red[2] = {0, 0};
};
Halves red_pixels(const fs::path& png) {
  const papilio::Image image = io::read_image_file(png);
  Halves h;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = &image.rgba[4 * (static_cast<std::size_t>(y) * image.width + x)];
      if (p[3] < 200) continue;
      const int side = x < image.width / 2 ? 0 : 1;
      ++h.opaque[side];
      if (p[0] > 60 && p[1] * 4 < p[0] && p[2] * 4 < p[0]) ++h.red[side];
    }
  return h;
}

// The first row's yaw (ry, degrees) of a .chan file.
double chan_yaw_deg(const fs::path& chan) {
  std::ifstream in(chan);
  double frame = 0, tx = 0, ty = 0, tz = 0, rx = 0, ry = 0;
  in >> frame >> tx >> ty >> tz >> rx >> ry;
  return ry;
}

TEST(GroupFlightGLTest, AnInstanceDrawsItsOwnModelFile) {
  const fs::path dir = fresh_folder("group_flight", "own_model");
  red_butterfly(dir);
  const std::string pair =
      "[[butterfly_instance]]\nname = \"a\"\nstart_m = [-0.25, 0, 0]\n"
      "[[butterfly_instance]]\nname = \"b\"\nstart_m = [0.25, 0, 0]\n";
  auto render = [&](const std::string& name, const std::string& scene) {
    std::ofstream(dir / (name + ".toml")) << scene;
    const CommandResult r =
        run_papilio("render --scene " + (dir / (name + ".toml")).string() +
                    " --frames 30 --size 320x180 --transparent --quiet --output " +
                    (dir / (name + "_####.png")).string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return red_pixels(dir / (name + "_0030.png"));
  };
  const Halves same = render("same", pair);  // both the bundled model: no red
  EXPECT_EQ(same.red[0] + same.red[1], 0);
  // b in red on its side; a, on the other, drawn and not red (a butterfly
  // drawing every model's nodes would be red on both).
  const Halves own = render("own", pair + "model_file = \"red.glb\"\n");
  const int b_side = own.red[0] > own.red[1] ? 0 : 1;
  EXPECT_GT(own.red[b_side], 20);  // 46 px measured at 320x180
  EXPECT_EQ(own.red[1 - b_side], 0);
  EXPECT_GT(own.opaque[1 - b_side], 20);
  // Nuke's .chan: b's body is its own model's, turned 90° from a's.
  const CommandResult chan =
      run_papilio("export --scene " + (dir / "own.toml").string() +
                  " --frames 0-1 --format chan --out " + (dir / "o.chan").string());
  ASSERT_EQ(chan.exit_code, 0) << chan.err;
  const double turn = chan_yaw_deg(dir / "o_b.chan") - chan_yaw_deg(dir / "o_a.chan");
  EXPECT_NEAR(std::abs(std::remainder(turn, 360.0)), 90.0, 1e-3) << turn;
  // b's own copy in an export: its nodes, its meshes.
  const CommandResult e =
      run_papilio("export --scene " + (dir / "own.toml").string() +
                  " --frames 0-10 --format gltf --out " + (dir / "own.gltf").string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  std::ifstream in(dir / "own.gltf");
  const nlohmann::json j = nlohmann::json::parse(in);
  int a_wing_mesh = -1, b_wing_mesh = -1;
  for (const auto& n : j["nodes"]) {
    if (n.value("name", "") == "a_wing_left") a_wing_mesh = n.value("mesh", -1);
    if (n.value("name", "") == "b_wing_left") b_wing_mesh = n.value("mesh", -1);
  }
  EXPECT_GE(a_wing_mesh, 0);
  EXPECT_GE(b_wing_mesh, 0);
  EXPECT_NE(a_wing_mesh, b_wing_mesh);
}

// Exit 2 with the message, and no frame written.
void expect_refused(const std::string& name, const std::string& scene, const std::string& message) {
  const fs::path dir = fresh_folder("group_flight", name);
  std::ofstream(dir / "scene.toml") << scene;
  const CommandResult r = run_papilio("render --scene " + (dir / "scene.toml").string() +
                                      " --frames 0-1 --size 64x36 --quiet --output " +
                                      (dir / "out" / "f_####.png").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "f_0000.png"));
}

TEST(GroupFlightGLTest, BadGroupsAreRefusedNamingWhatIsWrong) {
  expect_refused("no_scene_path", "[[butterfly_instance]]\nname = \"a\"\npath = \"scene\"\n",
                 "butterfly_instance 'a' has path = \"scene\", and the scene has no [path]");
  expect_refused("path_unflown",
                 "[[path.waypoint]]\nposition_m = [0, 0, 4]\n[[butterfly_instance]]\n",
                 "the scene's [path] is flown by none of its 1 [[butterfly_instance]] tables");
  expect_refused("close_starts",
                 "[flock]\nseparation_m = 0.3\n[[butterfly_instance]]\nname = \"a\"\n"
                 "path = \"scene\"\n[[butterfly_instance]]\nname = \"b\"\n"
                 "start_m = [0.1, 0, 0]\npath = \"scene\"\n"
                 "[[path.waypoint]]\nposition_m = [0, 0, 4]\n",
                 "'a' and 'b' come within 0.1 m at t = 0 s (flock.separation_m = 0.3 m): they "
                 "start that close");
  expect_refused("crowded_flock", "[flock]\ncount = 50\nseparation_m = 1\n", "no room for member");
  expect_refused("missing_model", "[[butterfly_instance]]\nmodel_file = \"missing.glb\"\n",
                 "missing.glb");
  // 2000 planned over a 1500 s path: refused at once, before any plan.
  expect_refused("long_path",
                 "[flock]\ncount = 2000\nscatter_m = [20, 2, 20]\n"
                 "[[path.waypoint]]\nposition_m = [0, 0, 3000]\n",
                 "x 8 (each one's trim or plan) = ");
}

}  // namespace
}  // namespace papilio::testing
