// render --output f_####.exr: multi-layer EXR frames read back with
// OpenEXR's own API and checked against the PNG render and the sidecars of
// the same frames.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "io/exr/cryptomatte.h"
#include "io/image/image_decode.h"
#include "io/model/model_import.h"
#include "support/command_line.h"
#include "support/projection.h"
#include "support/read_exr.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kAllPasses =
    R"(--set "render.passes=['beauty','depth','motion','cryptomatte']")";

struct Rendered {
  fs::path dir;
  ExrContents exr;
  nlohmann::json now, next;  // the PNG sidecars of frames 300 and 301
};

const Rendered& frame_300() {
  static const Rendered r = [] {
    Rendered out;
    // ctest runs each test in its own process, at once: one folder per test.
    out.dir = fresh_folder(
        "exr_cli",
        std::string("frame300_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const std::string common = "render --quiet --size 320x180 ";
    EXPECT_EQ(run_papilio(common + "--frames 300 " + kAllPasses + " --output " +
                          (out.dir / "f_####.exr").string())
                  .exit_code,
              0);
    EXPECT_EQ(run_papilio(common + "--frames 300,301 --sidecar --output " +
                          (out.dir / "p_####.png").string())
                  .exit_code,
              0);
    out.exr = read_exr(out.dir / "f_0300.exr");
    out.now = nlohmann::json::parse(file_text(out.dir / "p_0300.json"));
    out.next = nlohmann::json::parse(file_text(out.dir / "p_0301.json"));
    return out;
  }();
  return r;
}

glm::dvec3 body_centre(const nlohmann::json& car) {
  const auto& b = car["body_to_world"];
  return {b[0][3].get<double>(), b[1][3].get<double>(), b[2][3].get<double>()};
}

glm::dvec3 camera_position(const nlohmann::json& car) {
  const auto& p = car["camera"]["extrinsics"]["position_m"];
  return {p[0].get<double>(), p[1].get<double>(), p[2].get<double>()};
}

TEST(ExrGLTest, TheFrameHoldsEveryLayerAndTheCamera) {
  const ExrContents& e = frame_300().exr;
  std::vector<std::string> names;
  for (const auto& [name, values] : e.channels) names.push_back(name);
  std::vector<std::string> expected = {"A", "B", "G", "R", "Z", "motion.u", "motion.v"};
  for (const char* layer : {"CryptoObject00", "CryptoObject01", "CryptoObject02"})
    for (const char* c : {".A", ".B", ".G", ".R"}) expected.push_back(std::string(layer) + c);
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(names, expected);
  EXPECT_FALSE(e.full_float.at("R"));  // half
  EXPECT_TRUE(e.full_float.at("Z"));
  EXPECT_TRUE(e.full_float.at("CryptoObject00.R"));
  EXPECT_EQ(e.width, 320);
  EXPECT_EQ(e.compression, "zip");
  // The camera as the sidecar has it (Imath's matrix is glm's transposed).
  const auto& w = frame_300().now["camera"]["extrinsics"]["world_to_camera"];
  const Imath::M44f& m = e.matrices.at("worldToCamera");
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(m[c][r], w[r][c].get<double>(), 1e-5);
  const double fov = frame_300().now["camera"]["intrinsics"]["vertical_fov_deg"].get<double>();
  EXPECT_NEAR(e.floats.at("focalLength_mm"), 12.0 / std::tan(glm::radians(0.5 * fov)),
              1e-3);  // 24 mm sensor height
}

// OpenEXR's own command-line reader (Debian's openexr) lists the same layers.
TEST(ExrGLTest, ExrheaderReadsTheFile) {
  const CommandResult r = run_command("exrheader " + (frame_300().dir / "f_0300.exr").string());
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* line : {"CryptoObject02.A, 32-bit floating-point", "R, 16-bit floating-point",
                           "Z, 32-bit floating-point", "motion.v, 16-bit floating-point",
                           "compression (type compression): zip", "worldToCamera (type m44f)"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " not in\n" << r.out;
}

// The share of pixels where a PNG equals the EXR's beauty after the filmic
// curve and sRGB within 1/255, among those where neither clips and one
// surface covers the pixel and its neighbours whole (by the mattes).
struct BeautyMatch {
  int compared = 0, within = 0;
};
BeautyMatch beauty_against_png(const ExrContents& exr, const Image& png) {
  const auto tone = [](double x) {
    x *= 0.6;  // lighting.glsl's filmic()
    const double y = std::clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
    return y <= 0.0031308 ? 12.92 * y : 1.055 * std::pow(y, 1.0 / 2.4) - 0.055;
  };
  BeautyMatch m;
  for (int y = 1; y < exr.height - 1; ++y)
    for (int x = 1; x < exr.width - 1; ++x) {
      bool whole = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          whole = whole && exr.at("CryptoObject00.G", x + dx, y + dy) == 1.0f &&
                  exr.at("CryptoObject00.R", x + dx, y + dy) == exr.at("CryptoObject00.R", x, y);
      if (!whole) continue;
      bool unclipped = true;
      long worst = 0;
      for (int c = 0; c < 3; ++c) {
        const double v = tone(exr.at(std::string(1, "RGB"[c]), x, y));
        unclipped = unclipped && v < 0.999;
        const long byte = png.rgba[(static_cast<std::size_t>(y) * png.width + x) * 4 + c];
        worst = std::max(worst, std::abs(std::lround(v * 255.0) - byte));
      }
      if (!unclipped) continue;
      ++m.compared;
      m.within += worst <= 1;
    }
  return m;
}

// Beauty: the PNG is this linear light after its tone curve. In the meadow
// the plants' edges differ (the PNG blends them after the curve, the EXR
// before), so there the bound is 98 %; on the checker, 99.9 %.
TEST(ExrGLTest, TheBeautyIsThePngBeforeItsToneCurve) {
  const BeautyMatch meadow =
      beauty_against_png(frame_300().exr, io::read_image_file(frame_300().dir / "p_0300.png"));
  const fs::path dir = fresh_folder("exr_cli", "checker");
  const std::string common =
      "render --quiet --size 320x180 --frames 300 --set "
      "environment.style=checker ";
  ASSERT_EQ(
      run_papilio(common + kAllPasses + " --output " + (dir / "f_####.exr").string()).exit_code, 0);
  ASSERT_EQ(run_papilio(common + "--output " + (dir / "p_####.png").string()).exit_code, 0);
  const BeautyMatch checker =
      beauty_against_png(read_exr(dir / "f_0300.exr"), io::read_image_file(dir / "p_0300.png"));
  std::printf("beauty within 1/255 of the PNG: meadow %d of %d, checker %d of %d pixels\n",
              meadow.within, meadow.compared, checker.within, checker.compared);
  ASSERT_GT(meadow.compared, 30000);
  ASSERT_GT(checker.compared, 30000);
  EXPECT_GE(meadow.within, 0.98 * meadow.compared);
  EXPECT_GE(checker.within, 0.999 * checker.compared);
}

// How far the ray through pixel (x + 0.5, y + 0.5) runs from the camera to the
// bundled butterfly's body meshes, posed by the sidecar's body_to_world
// (Moller-Trumbore on every triangle; the body is a few hundred).
double ray_to_body_m(const nlohmann::json& car, int x, int y) {
  const scene::Model model =
      io::load_model(std::string(PAPILIO_SOURCE_DIR) + "/assets/butterfly.glb");
  std::vector<glm::dmat4> rest(model.nodes.size());
  int body = -1;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const auto& node = model.nodes[n];
    rest[n] = node.parent >= 0
                  ? rest[static_cast<std::size_t>(node.parent)] * glm::dmat4(node.local_transform)
                  : glm::dmat4(node.local_transform);
    if (node.name == "body") body = static_cast<int>(n);
  }
  EXPECT_GE(body, 0);
  glm::dmat4 body_to_world(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) body_to_world[c][r] = car["body_to_world"][r][c].get<double>();
  const auto& k = car["camera"]["intrinsics"];
  const auto& w = car["camera"]["extrinsics"]["camera_to_world"];
  glm::dmat3 to_world(1.0);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) to_world[c][r] = w[r][c].get<double>();
  const glm::dvec3 origin = camera_position(car);
  const glm::dvec3 dir = glm::normalize(
      to_world * glm::dvec3((x + 0.5 - k["cx_px"].get<double>()) / k["fx_px"].get<double>(),
                            -(y + 0.5 - k["cy_px"].get<double>()) / k["fy_px"].get<double>(),
                            -1.0));
  double nearest = INFINITY;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    bool under_body = false;
    for (int a = static_cast<int>(n); a >= 0; a = model.nodes[static_cast<std::size_t>(a)].parent)
      under_body = under_body || a == body;
    const std::string& name = model.nodes[n].name;
    if (!under_body || name.find("wing") != std::string::npos) continue;
    const glm::dmat4 to =
        body_to_world * glm::inverse(rest[static_cast<std::size_t>(body)]) * rest[n];
    for (const int mi : model.nodes[n].meshes) {
      const scene::Mesh& mesh = model.meshes[static_cast<std::size_t>(mi)];
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        glm::dvec3 v[3];
        for (int i = 0; i < 3; ++i)
          v[i] = glm::dvec3(
              to * glm::dvec4(glm::dvec3(mesh.vertices[mesh.indices[t + i]].position), 1.0));
        const glm::dvec3 e1 = v[1] - v[0], e2 = v[2] - v[0], p = glm::cross(dir, e2);
        const double det = glm::dot(e1, p);
        if (std::abs(det) < 1e-15) continue;
        const glm::dvec3 s0 = origin - v[0];
        const double u = glm::dot(s0, p) / det;
        const glm::dvec3 q = glm::cross(s0, e1);
        const double vv = glm::dot(dir, q) / det, d = glm::dot(e2, q) / det;
        if (u >= 0 && vv >= 0 && u + vv <= 1 && d > 0) nearest = std::min(nearest, d);
      }
    }
  }
  return nearest;
}

TEST(ExrGLTest, DepthAndMotionAtTheBodyAreItsOwn) {
  const Rendered& r = frame_300();
  const glm::dvec3 body = body_centre(r.now);
  const glm::dvec2 at = project_to_pixel(r.now, body);
  const int x = static_cast<int>(at.x), y = static_cast<int>(at.y);
  const double centre = glm::distance(camera_position(r.now), body);
  const double surface = ray_to_body_m(r.now, x, y);
  const double z = r.exr.at("Z", x, y);
  std::printf(
      "body centre at (%.2f, %.2f) px: Z %.5f m; the ray meets the body at %.5f m, "
      "its centre is %.5f m away\n",
      at.x, at.y, z, surface, centre);
  // Z is the camera distance to what the pixel sees: the body's near surface,
  // a few millimetres before its centre.
  EXPECT_NEAR(z, surface, 1e-3);
  EXPECT_LT(centre - surface, 0.01);
  // The body's motion: its centre's projections one frame apart (y up in EXR).
  const glm::dvec2 moved = project_to_pixel(r.next, body_centre(r.next)) - at;
  std::printf("motion (%.3f, %.3f) px, projections (%.3f, %.3f) px\n", r.exr.at("motion.u", x, y),
              r.exr.at("motion.v", x, y), moved.x, -moved.y);
  EXPECT_NEAR(r.exr.at("motion.u", x, y), moved.x, 0.25);
  EXPECT_NEAR(r.exr.at("motion.v", x, y), -moved.y, 0.25);
}

// Blender's Vector: X, Y the motion from the previous frame, Z, W to the
// next (EEVEE's velocity layout), in pixels, y up.
TEST(ExrGLTest, BlendersVectorLooksBackAFrameAndAhead) {
  const fs::path dir = fresh_folder("exr_cli", "vector");
  const std::string common = "render --quiet --size 320x180 ";
  ASSERT_EQ(run_papilio(common + R"(--frames 300 --set "render.passes=['motion','vector']" )" +
                        "--output " + (dir / "v_####.exr").string())
                .exit_code,
            0);
  ASSERT_EQ(
      run_papilio(common + "--frames 299-301 --sidecar --output " + (dir / "p_####.png").string())
          .exit_code,
      0);
  const ExrContents v = read_exr(dir / "v_0300.exr");
  for (const char* c : {"Vector.X", "Vector.Y", "Vector.Z", "Vector.W"}) {
    ASSERT_TRUE(v.channels.count(c)) << c;
    EXPECT_FALSE(v.full_float.at(c)) << c << " is half";
  }
  EXPECT_EQ(v.channels.at("Vector.Z"), v.channels.at("motion.u"));
  EXPECT_EQ(v.channels.at("Vector.W"), v.channels.at("motion.v"));
  const auto before = nlohmann::json::parse(file_text(dir / "p_0299.json"));
  const auto now = nlohmann::json::parse(file_text(dir / "p_0300.json"));
  const glm::dvec2 at = project_to_pixel(now, body_centre(now));
  const int x = static_cast<int>(at.x), y = static_cast<int>(at.y);
  const glm::dvec2 moved = at - project_to_pixel(before, body_centre(before));
  std::printf("vector from the previous frame (%.3f, %.3f) px, projections (%.3f, %.3f) px\n",
              v.at("Vector.X", x, y), v.at("Vector.Y", x, y), moved.x, -moved.y);
  EXPECT_NEAR(v.at("Vector.X", x, y), moved.x, 0.25);
  EXPECT_NEAR(v.at("Vector.Y", x, y), -moved.y, 0.25);
  EXPECT_GT(std::abs(moved.x) + std::abs(moved.y), 1.0) << "the body moves on screen";

  // The clip's first frame has no previous one: there it stands still.
  ASSERT_EQ(
      run_papilio(R"(render --quiet --size 64x36 --frames 0 --set "render.passes=['vector']" )"
                  "--output " +
                  (dir / "first_####.exr").string())
          .exit_code,
      0);
  const ExrContents first = read_exr(dir / "first_0000.exr");
  for (const char* c : {"Vector.X", "Vector.Y"})
    for (float value : first.channels.at(c)) ASSERT_EQ(value, 0.0f) << c;
}

TEST(ExrGLTest, MattesCoverEveryPixelOnceAndNameTheFourObjects) {
  const ExrContents& e = frame_300().exr;
  std::string manifest;
  for (const auto& [name, value] : e.strings)
    if (name.size() > 9 && name.substr(name.size() - 9) == "/manifest") manifest = value;
  const nlohmann::json m = nlohmann::json::parse(manifest);
  ASSERT_EQ(m.size(), 4u) << manifest;
  for (const char* object : {"body", "wing_left", "wing_right", "ground"})
    EXPECT_TRUE(m.contains(object));
  char body_hex[16];
  std::snprintf(body_hex, sizeof body_hex, "%08x", io::murmur3_32("body"));
  EXPECT_EQ(m["body"], body_hex);
  // Ground or butterfly under every pixel below the horizon: coverage sums to 1.
  int counted = 0;
  for (int y = e.height / 2; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x) {
      double sum = 0;
      for (const char* layer : {"CryptoObject00", "CryptoObject01", "CryptoObject02"})
        sum += e.at(std::string(layer) + ".G", x, y) + e.at(std::string(layer) + ".A", x, y);
      EXPECT_NEAR(sum, 1.0, 1e-3) << x << "," << y;
      ++counted;
    }
  EXPECT_GT(counted, 0);
  // The body's id where the body is.
  const glm::dvec2 at = project_to_pixel(frame_300().now, body_centre(frame_300().now));
  EXPECT_EQ(e.at("CryptoObject00.R", static_cast<int>(at.x), static_cast<int>(at.y)),
            io::cryptomatte_id_float(io::murmur3_32("body")));
}

// The set in the data passes (docs/set.md): the fence's two nodes are
// mattes by their names, Z is the distance to the fence's face, and its
// motion is the camera's alone (the set stands still).
TEST(ExrGLTest, TheSetIsInTheMattesDepthAndMotionByItsNodeNames) {
  const fs::path dir = fresh_folder("exr_cli", "set");
  const std::string common =
      "render --quiet --size 320x180 --scene " PAPILIO_SOURCE_DIR "/docs/scenes/fence_gap.toml ";
  ASSERT_EQ(run_papilio(common + "--frames 40 " + kAllPasses + " --output " +
                        (dir / "f_####.exr").string())
                .exit_code,
            0);
  ASSERT_EQ(
      run_papilio(common + "--frames 40,41 --sidecar --output " + (dir / "p_####.png").string())
          .exit_code,
      0);
  const ExrContents e = read_exr(dir / "f_0040.exr");
  const nlohmann::json now = nlohmann::json::parse(file_text(dir / "p_0040.json"));
  const nlohmann::json next = nlohmann::json::parse(file_text(dir / "p_0041.json"));
  std::string manifest;
  for (const auto& [name, value] : e.strings)
    if (name.size() > 9 && name.substr(name.size() - 9) == "/manifest") manifest = value;
  const nlohmann::json m = nlohmann::json::parse(manifest);
  for (const char* object :
       {"body", "wing_left", "wing_right", "fence_left", "fence_right", "ground"})
    EXPECT_TRUE(m.contains(object)) << manifest;
  // The fence's near face is the plane z = 3 (docs/scenes/fence.obj):
  // fence_right spans x -3..-0.15, y -1..2, and fills the left of frame 40
  // beside the gap (fence_left is out of the follow camera's view).
  int seen = 0;
  for (const glm::dvec3 point : {glm::dvec3(-0.5, -0.3, 3.0), glm::dvec3(-0.8, -0.6, 3.0),
                                 glm::dvec3(-0.3, 0.3, 3.0), glm::dvec3(-0.8, 0.3, 3.0)}) {
    const char* node = "fence_right";
    const glm::dvec2 at = project_to_pixel(now, point);
    const int x = static_cast<int>(at.x), y = static_cast<int>(at.y);
    if (x < 0 || y < 0 || x >= e.width || y >= e.height) continue;
    ++seen;
    EXPECT_EQ(e.at("CryptoObject00.R", x, y), io::cryptomatte_id_float(io::murmur3_32(node)))
        << node << " at " << x << "," << y;
    // Z along the pixel centre's ray: within 2 cm of the point half a pixel away.
    const double distance = glm::distance(camera_position(now), point);
    EXPECT_NEAR(e.at("Z", x, y), distance, 0.02) << node;
    const glm::dvec2 moved = project_to_pixel(next, point) - at;
    EXPECT_NEAR(e.at("motion.u", x, y), moved.x, 0.25) << node;
    EXPECT_NEAR(e.at("motion.v", x, y), -moved.y, 0.25) << node;
  }
  EXPECT_EQ(seen, 4);
}

TEST(ExrGLTest, PassesAreForExrAndNamedOnce) {
  const fs::path dir = fresh_folder("exr_cli", "refused");
  const CommandResult png = run_papilio(std::string("render --quiet --frames 0 ") + kAllPasses +
                                        " --output " + (dir / "f_####.png").string());
  EXPECT_EQ(png.exit_code, 2);
  EXPECT_NE(png.err.find("only an EXR output takes passes"), std::string::npos) << png.err;
  const CommandResult twice =
      run_papilio(R"(render --quiet --frames 0 --set "render.passes=['depth','depth']" --output )" +
                  (dir / "f_####.exr").string());
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.err.find("render.passes"), std::string::npos) << twice.err;
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
}  // namespace papilio::testing
