// --sidecar: the camera and body transforms it records locate the butterfly in
// the rendered PNG, per frame or in one clip file.
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/image/image_decode.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) { return testing::fresh_folder("sidecar", name); }

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

// Column vector p through a matrix stored as rows.
std::array<double, 4> apply(const nlohmann::json& rows, std::array<double, 4> p) {
  std::array<double, 4> out{};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[r] += rows[r][c].get<double>() * p[c];
  return out;
}

TEST(SidecarGLTest, PerFrameJsonLocatesTheBodyInTheImage) {
  const fs::path dir = fresh_folder("frame");
  const CommandResult r =
      run_papilio("render --frames 40-41 --size 256x144 --transparent --quiet --sidecar --output " +
                  (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = read_json(dir / "f_0040.json");
  EXPECT_EQ(j["frame"], 40);
  EXPECT_EQ(j["image"], "f_0040.png");
  EXPECT_NEAR(j["time_s"].get<double>(), 40.0 / 60.0, 1e-12);
  EXPECT_NEAR(j["physics"]["t_s"].get<double>(), 40.0 / 60.0, 1e-12);
  // Body origin: world from body_to_world, camera frame from world_to_camera,
  // pixels from the pinhole intrinsics.
  const auto world = apply(j["body_to_world"], {0, 0, 0, 1});
  EXPECT_NEAR(world[1], j["physics"]["y_m"].get<double>(), 1e-5);
  EXPECT_NEAR(world[2], j["physics"]["z_m"].get<double>(), 1e-5);
  const auto cam = apply(j["camera"]["extrinsics"]["world_to_camera"], world);
  const auto& k = j["camera"]["intrinsics"];
  ASSERT_LT(cam[2], 0.0);  // in front of the camera
  const double u = k["cx_px"].get<double>() + k["fx_px"].get<double>() * cam[0] / -cam[2];
  const double v = k["cy_px"].get<double>() - k["fy_px"].get<double>() * cam[1] / -cam[2];
  const papilio::Image image = io::read_image_file(dir / "f_0040.png");
  const int w = image.width, h = image.height;
  const std::uint8_t* px = image.rgba.data();
  // Opaque butterfly pixels within 2 px of the projected body origin.
  int opaque_near = 0;
  for (int y = static_cast<int>(v) - 2; y <= static_cast<int>(v) + 2; ++y)
    for (int x = static_cast<int>(u) - 2; x <= static_cast<int>(u) + 2; ++x)
      if (x >= 0 && y >= 0 && x < w && y < h && px[(y * w + x) * 4 + 3] > 128) ++opaque_near;
  // And the empty corner is transparent, so the check can fail.
  EXPECT_EQ(px[3], 0);
  EXPECT_GT(opaque_near, 0) << "projected body origin at (" << u << ", " << v << ")";
}

// A flock's sidecar lists every butterfly: each one's body projects onto
// its own opaque pixels, and they are all in different places.
TEST(SidecarGLTest, AFlocksSidecarLocatesEveryButterfly) {
  const fs::path dir = fresh_folder("flock");
  const CommandResult r = run_papilio(
      "render --frames 120 --size 320x180 --transparent --quiet --sidecar --set flock.count=12 "
      "--set flock.scatter_m=[0.6,0.2,0.3] --output " +
      (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = read_json(dir / "f_0120.json");
  ASSERT_TRUE(j.contains("butterflies"));
  EXPECT_FALSE(j.contains("body_to_world"));
  ASSERT_EQ(j["butterflies"].size(), 12u);
  const papilio::Image image = io::read_image_file(dir / "f_0120.png");
  const auto& k = j["camera"]["intrinsics"];
  std::vector<std::array<double, 4>> bodies;
  int located = 0;
  for (std::size_t b = 0; b < 12; ++b) {
    const nlohmann::json& one = j["butterflies"][b];
    char name[48];
    std::snprintf(name, sizeof name, "flock_%04zu", b);
    EXPECT_EQ(one["name"], name);
    EXPECT_GE(one["scale"].get<double>(), 0.9);
    EXPECT_LE(one["scale"].get<double>(), 1.1);
    const auto world = apply(one["body_to_world"], {0, 0, 0, 1});
    EXPECT_NEAR(world[2], one["physics"]["z_m"].get<double>(), 1e-5);
    for (const auto& other : bodies)
      EXPECT_GT(std::hypot(world[0] - other[0], world[1] - other[1], world[2] - other[2]), 1e-3);
    bodies.push_back(world);
    const auto cam = apply(j["camera"]["extrinsics"]["world_to_camera"], world);
    if (cam[2] >= 0) continue;
    const double u = k["cx_px"].get<double>() + k["fx_px"].get<double>() * cam[0] / -cam[2];
    const double v = k["cy_px"].get<double>() - k["fy_px"].get<double>() * cam[1] / -cam[2];
    int opaque = 0;
    for (int y = static_cast<int>(v) - 1; y <= static_cast<int>(v) + 1; ++y)
      for (int x = static_cast<int>(u) - 1; x <= static_cast<int>(u) + 1; ++x)
        if (x >= 0 && y >= 0 && x < image.width && y < image.height &&
            image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4 + 3] > 128)
          ++opaque;
    if (opaque > 0) ++located;
  }
  // Every butterfly in view sits on its own pixels (one may hide behind another's wing).
  EXPECT_GE(located, 11);
}

// [[butterfly_instance]]: each starts where its table says, flies its own
// heading, and is sized by its own wing length.
TEST(SidecarGLTest, ButterflyInstancesStartWhereTheySayAndFlyTheirHeading) {
  const fs::path dir = fresh_folder("instances");
  std::ofstream(dir / "scene.toml")
      << "[[butterfly_instance]]\nname = \"lead\"\n"
         "[[butterfly_instance]]\nname = \"east\"\nstart_m = [0.5, 0.2, -0.5]\nheading_deg = 90\n"
         "[[butterfly_instance]]\nstart_m = [-0.5, 0, -0.5]\nwing_length_m = 0.066\nphase = 0.5\n";
  const CommandResult r = run_papilio("render --scene " + (dir / "scene.toml").string() +
                                      " --frames 0,240 --size 320x180 --quiet --sidecar --output " +
                                      (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json start = read_json(dir / "f_0000.json");
  const nlohmann::json later = read_json(dir / "f_0240.json");
  ASSERT_EQ(start["butterflies"].size(), 3u);
  EXPECT_EQ(start["butterflies"][0]["name"], "lead");
  EXPECT_EQ(start["butterflies"][1]["name"], "east");
  EXPECT_EQ(start["butterflies"][2]["name"], "butterfly_03");
  const std::array<std::array<double, 3>, 3> starts{{{0, 0, 0}, {0.5, 0.2, -0.5}, {-0.5, 0, -0.5}}};
  for (std::size_t b = 0; b < 3; ++b) {
    const auto at = apply(start["butterflies"][b]["body_to_world"], {0, 0, 0, 1});
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(at[c], starts[b][c], 1e-6) << b << " axis " << c;
  }
  // East (heading 90°) has flown along +x; the lead along +z.
  const auto east = apply(later["butterflies"][1]["body_to_world"], {0, 0, 0, 1});
  EXPECT_GT(east[0] - 0.5, 5.0);
  EXPECT_NEAR(east[2], -0.5, 0.3);
  const auto lead = apply(later["butterflies"][0]["body_to_world"], {0, 0, 0, 1});
  EXPECT_GT(lead[2], 5.0);
  EXPECT_NEAR(lead[0], 0.0, 0.3);
  EXPECT_NEAR(start["butterflies"][2]["scale"].get<double>(), 0.066 / 0.055, 1e-9);
}

TEST(SidecarGLTest, ClipModeWritesOneFileWithEveryFrame) {
  const fs::path dir = fresh_folder("clip");
  const CommandResult r =
      run_papilio("render --frames 10-14 --size 64x36 --quiet --sidecar clip --output " +
                  (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = read_json(dir / "f_clip.json");
  ASSERT_EQ(j["frames"].size(), 5u);
  EXPECT_EQ(j["frames"][0]["frame"], 10);
  EXPECT_EQ(j["fps"], 60.0);
  EXPECT_TRUE(j.contains("conventions"));
  EXPECT_FALSE(fs::exists(dir / "f_0010.json"));
}

TEST(SidecarGLTest, UnknownModeIsBadInput) {
  const fs::path dir = fresh_folder("bad_mode");
  const CommandResult r =
      run_papilio("render --frames 0 --size 64x36 --quiet --sidecar=sometimes --output " +
                  (dir / "f_#.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--sidecar 'sometimes'"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace papilio::testing
