// Golden-image tests (DESIGN.md "Golden-image tests"): small frames rendered
// through the path users take (a scene + `--set`-style overrides into
// clip::render_clip, which writes the PNG), compared with the PNGs committed
// in tests/golden/. Exact bytes first; otherwise pixels within the tolerance of
// golden_image.h (max channel diff <= 8, <= 0.5 % of pixels off by > 2), and
// both figures are printed on every mismatch.
//
// Regenerate on purpose (after an intended change of the look):
//   PAPILIO_UPDATE_GOLDENS=1 ctest --test-dir BUILD -R GoldenGLTest
// which rewrites tests/golden/*.png and tests/golden/GOLDEN_INFO.txt.
//
// Frame choice: at fps 60, frame 6k shows t = 0.1 k s, where θ = Θ sin(2π f t)
// crosses 0 with ω = 2π f Θ at its maximum: mid-upstroke (φ = φ_up). k = 20
// (frame 120, t = 2 s) is long after the follow camera's beat averaging has
// settled (it needs one stroke period). The fixed camera stands beside the
// path at z = 34 m, so its golden uses k = 102 (frame 612, t = 10.2 s), when the
// butterfly (z = 33.4 m, in level flight) is 0.8 m from it, just before it passes.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>

#include "clip/render_clip.h"
#include "golden_image.h"
#include "io/export/gltf_writer.h"
#include "io/scene/scene_file.h"
#include "tools/butterfly_model.h"

namespace papilio::golden {
namespace {

constexpr int kWidth = 256;
constexpr int kHeight = 144;
constexpr int kUpstrokeFrame = 120;       // t = 2.0 s: θ = 0, ω = ω_max (mid-upstroke)
constexpr int kFixedUpstrokeFrame = 612;  // t = 10.2 s: the same phase, near the fixed camera
constexpr int kMeadowFrame = 240;         // t = 4 s: mid-upstroke, the orbit camera in front
constexpr int kTurnBankFrame = 234;       // t = 3.9 s: mid-upstroke, mid-turn
constexpr int kGardenFrame = 60;          // t = 1 s: the garden's bed, flowers and fence ahead

struct GoldenCase {
  std::string name;  // golden file is tests/golden/<name>.png
  int frame = kUpstrokeFrame;
  std::string what;                    // for GOLDEN_INFO.txt
  std::vector<std::string> overrides;  // --set style, after the scene file
};

// Every golden, so any one test can write the whole GOLDEN_INFO.txt.
const std::vector<GoldenCase>& golden_cases() {
  static const std::vector<GoldenCase> cases = {
      {"follow_upstroke",
       kUpstrokeFrame,
       "default scene, --camera follow, environment.style checker",
       {"camera.mode=\"follow\"", "environment.style=\"checker\""}},
      {"side_upstroke",
       kUpstrokeFrame,
       "default scene, --camera side (trail on), environment.style checker",
       {"camera.mode=\"side\"", "environment.style=\"checker\""}},
      {"fixed_upstroke",
       kFixedUpstrokeFrame,
       "default scene, --camera fixed, environment.style checker",
       {"camera.mode=\"fixed\"", "environment.style=\"checker\""}},
      {"transparent_upstroke",
       kUpstrokeFrame,
       "default scene, --camera follow --transparent (RGBA, straight alpha)",
       {"camera.mode=\"follow\"", "render.transparent=true"}},
      {"user_model_upstroke",
       kUpstrokeFrame,
       "user scene file: [model] a generated .gltf+.bin (wing length 0.07 m, nodes Thorax/LeftWing/"
       "RightWing), --camera follow, environment.style checker",
       {"environment.style=\"checker\""}},
      {"meadow_backlit",
       kMeadowFrame,
       "default scene (meadow), --camera orbit from 10° below, in front of the butterfly: "
       "the wings back-lit by the sun, haze on the ground",
       {"camera.mode=\"orbit\"", "camera.orbit_elevation_deg=-10"}},
      {"studio_follow",
       kUpstrokeFrame,
       "default scene, environment.style studio, --camera follow",
       {"camera.mode=\"follow\"", "environment.style=\"studio\""}},
      {"turn_bank",
       kTurnBankFrame,
       "user scene file: [path] a 270° left turn of radius 1.2 m at 2 m/s, planned; heading "
       "about 180°, bank 18.5°, seen from behind; --camera follow --transparent",
       {"camera.mode=\"follow\"", "render.transparent=true"}},
      {"garden_set",
       kGardenFrame,
       "docs/scenes/garden.toml: the shipped garden set (assets/garden.glb) drawn, lit and "
       "shadowing, the planned flight threading it; --camera follow, environment.style studio",
       {"camera.mode=\"follow\"", "environment.style=\"studio\""}},
      {"flock_cruise",
       kUpstrokeFrame,
       "default scene, [flock] count 40 (seed 1: sizes 0.9-1.1, frequencies +-5 %, phases and "
       "tints of their own), each trimmed level; --camera follow on the flock's mean, "
       "--transparent",
       {"flock.count=40", "camera.mode=\"follow\"", "render.transparent=true"}},
  };
  return cases;
}

const GoldenCase& golden_case(const std::string& name) {
  for (const GoldenCase& c : golden_cases())
    if (c.name == name) return c;
  throw std::logic_error("no golden case " + name);
}

void write_golden_info(const clip::RenderResult& r) {
  std::ostringstream s;
  s << "# Goldens of tests/golden/golden_gltest.cpp, " << kWidth << "x" << kHeight
    << ", msaa 4, fps 60; frames 6k (t = 0.1 k s) are mid-upstroke (theta = 0, omega max).\n"
    << "# Regenerate: PAPILIO_UPDATE_GOLDENS=1 ctest --test-dir BUILD -R GoldenGLTest\n"
    << "# Tolerance when not byte-identical: max channel diff <= 8 and <= 0.5 % of pixels off by > "
       "2.\n"
    << "GL_RENDERER: " << r.gl_renderer << "\n"
    << "GL_VERSION: " << r.gl_version << "\n";
  for (const GoldenCase& c : golden_cases())
    s << c.name << ".png: frame " << c.frame << " (t = " << c.frame / 60.0 << " s), " << c.what
      << "\n";
  const std::string text = s.str();
  write_bytes_atomically(golden_dir() / "GOLDEN_INFO.txt", {text.begin(), text.end()});
}

std::string recorded_renderer() {
  std::ifstream in(golden_dir() / "GOLDEN_INFO.txt");
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("GL_RENDERER:", 0) == 0 || line.rfind("GL_VERSION:", 0) == 0) out += line + "; ";
  return out.empty() ? "(no GOLDEN_INFO.txt)" : out;
}

// Renders one frame of `scene_file` (or the default scene) with the case's
// overrides through render_clip, then compares it with (or, in update
// mode, stores it as) tests/golden/<name>.png.
void check_golden(const std::string& name, const std::optional<fs::path>& scene_file = std::nullopt,
                  bool allow_misses = false) {
  const GoldenCase& gc = golden_case(name);
  const fs::path out_dir = work_dir(name);
  for (const char* suffix : {"_actual.png", "_diff.png", "_expected.png"})
    fs::remove(failure_dir() / (name + suffix));  // none left over from an earlier run
  std::vector<std::string> overrides = gc.overrides;
  overrides.push_back("render.width_px=" + std::to_string(kWidth));
  overrides.push_back("render.height_px=" + std::to_string(kHeight));
  overrides.push_back("render.msaa=4");
  overrides.push_back("render.fps=60");
  overrides.push_back("render.output=\"" + (out_dir / "frame_####.png").string() + "\"");

  clip::RenderOptions job;
  job.scene = io::load_scene(scene_file, overrides);
  job.frames = std::to_string(gc.frame) + "-" + std::to_string(gc.frame);
  job.quiet = true;
  job.allow_misses = allow_misses;
  const clip::RenderResult r = clip::render_clip(job);
  ASSERT_EQ(r.frames_written, 1);
  char number[16];
  std::snprintf(number, sizeof number, "%04d", gc.frame);
  const fs::path actual_path = out_dir / ("frame_" + std::string(number) + ".png");
  ASSERT_TRUE(fs::exists(actual_path)) << actual_path;
  const std::vector<std::uint8_t> actual_bytes = read_bytes(actual_path);
  const fs::path golden_path = golden_dir() / (name + ".png");

  if (update_goldens()) {
    write_bytes_atomically(golden_path, actual_bytes);
    write_golden_info(r);
    std::cout << "updated golden " << golden_path << " (" << actual_bytes.size() << " bytes; "
              << r.gl_renderer << ", " << r.gl_version << ")\n";
    return;
  }
  ASSERT_TRUE(fs::exists(golden_path))
      << "missing golden " << golden_path << "; create it with PAPILIO_UPDATE_GOLDENS=1";
  if (read_bytes(golden_path) == actual_bytes) return;  // exact: the normal case

  const papilio::Image expected = read_png(golden_path);
  const papilio::Image actual = decode_png(actual_bytes, actual_path.string());
  const Tolerance tolerance;
  const Comparison c = compare_images(expected, actual, tolerance);
  const std::string figures = c.describe(tolerance);
  std::cout << name << ": not byte-identical to " << golden_path << ": " << figures << "\n";
  if (c.same_size && c.max_channel_diff == 0) return;  // same pixels, other encoding
  if (c.within(tolerance)) return;

  fs::create_directories(failure_dir());
  const fs::path kept_actual = failure_dir() / (name + "_actual.png");
  const fs::path kept_diff = failure_dir() / (name + "_diff.png");
  const fs::path kept_expected = failure_dir() / (name + "_expected.png");
  write_bytes_atomically(kept_actual, actual_bytes);
  write_bytes_atomically(kept_expected, read_bytes(golden_path));
  if (c.same_size)
    write_bytes_atomically(kept_diff, io::encode_png(diff_image(expected, actual), false));
  ADD_FAILURE() << name << " differs from its golden beyond the tolerance: " << figures
                << "\n  expected: " << golden_path << "\n  actual:   " << kept_actual
                << "\n  diff (|expected - actual| x16): "
                << (c.same_size ? kept_diff.string() : std::string("(not written: sizes differ)"))
                << "\n  goldens made by: " << recorded_renderer()
                << "\n  this run: GL_RENDERER: " << r.gl_renderer
                << "; GL_VERSION: " << r.gl_version
                << "\n  if the change is intended, regenerate with PAPILIO_UPDATE_GOLDENS=1";
}

TEST(GoldenGLTest, FollowCameraMidUpstroke) { check_golden("follow_upstroke"); }

TEST(GoldenGLTest, SideCameraWithTrailMidUpstroke) { check_golden("side_upstroke"); }

TEST(GoldenGLTest, FixedCameraMidUpstroke) { check_golden("fixed_upstroke"); }

// Many butterflies, instanced, culled, tinted, far ones as their stand-ins.
TEST(GoldenGLTest, AFlockCruising) { check_golden("flock_cruise"); }

TEST(GoldenGLTest, MeadowBackLitFromTheOrbitCamera) { check_golden("meadow_backlit"); }

// The set drawn where its geometry projects, with its shadows (the analytic
// checks are tests/render/set_draw_gltest.cpp); this guards the whole look.
TEST(GoldenGLTest, TheGardenSet) {
  check_golden("garden_set", fs::path(PAPILIO_SOURCE_DIR) / "docs/scenes/garden.toml");
}

TEST(GoldenGLTest, StudioFollowCamera) { check_golden("studio_follow"); }

TEST(GoldenGLTest, TransparentStraightAlphaMidUpstroke) {
  check_golden("transparent_upstroke");
  // The transparent golden is RGBA with a background of alpha 0 and an opaque butterfly.
  const papilio::Image golden = read_png(golden_dir() / "transparent_upstroke.png");
  std::int64_t clear = 0, opaque = 0;
  for (std::size_t p = 3; p < golden.rgba.size(); p += 4) {
    clear += golden.rgba[p] == 0;
    opaque += golden.rgba[p] == 255;
  }
  EXPECT_GT(clear, std::int64_t(kWidth) * kHeight / 2) << "background should be transparent";
  EXPECT_GT(opaque, 50) << "the butterfly should be opaque";
}

// A user's own model, given through a scene file's [model] section: the
// procedural butterfly with a longer wing and other node names, written as
// .gltf + .bin (not our .glb), named relative to the scene file's folder.
TEST(GoldenGLTest, UserModelThroughSceneFileMidUpstroke) {
  const fs::path dir = work_dir("user_model_files");
  tools::ButterflyOptions options;
  options.wing_length_m = 0.07;
  options.texture_size_px = 256;
  scene::Model model = tools::make_butterfly_model(options);
  for (scene::ModelNode& n : model.nodes) {
    if (n.name == "butterfly")
      n.name = "Papilio_rig";
    else if (n.name == "body")
      n.name = "Thorax";
    else if (n.name == "thorax")
      n.name = "thorax_geo";
    else if (n.name == "wing_left")
      n.name = "LeftWing";
    else if (n.name == "wing_right")
      n.name = "RightWing";
  }
  io::write_gltf(model, dir / "user_butterfly.gltf", io::GltfFormat::gltf);
  ASSERT_TRUE(fs::exists(dir / "user_butterfly.bin"));
  const fs::path scene_path = dir / "user_scene.toml";
  {
    std::ofstream scene(scene_path);
    scene << "# A user's scene: their own model, their node names.\n"
             "[model]\n"
             "file = \"user_butterfly.gltf\"\n"
             "body_node = \"Thorax\"\n"
             "left_wing_node = \"LeftWing\"\n"
             "right_wing_node = \"RightWing\"\n"
             "\n[camera]\n"
             "mode = \"follow\"\n";
  }
  check_golden("user_model_upstroke", scene_path);
}

}  // namespace
}  // namespace papilio::golden

namespace papilio::golden {
namespace {

// The tilt of the butterfly's silhouette in a transparent frame: the angle of
// the principal axis of its alpha coverage against the image rows, in degrees
// (positive: falling to the right, image y down).
double silhouette_tilt_deg(const papilio::Image& image) {
  double w = 0, sx = 0, sy = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double a = image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4 + 3] / 255.0;
      w += a;
      sx += a * x;
      sy += a * y;
    }
  const double cx = sx / w, cy = sy / w;
  double xx = 0, yy = 0, xy = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double a = image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4 + 3] / 255.0;
      xx += a * (x - cx) * (x - cx);
      yy += a * (y - cy) * (y - cy);
      xy += a * (x - cx) * (y - cy);
    }
  return 0.5 * std::atan2(2 * xy, xx - yy) * 180 / 3.141592653589793;
}

// A planned turn (issue 9): the bank the planner flies shows in the frame. The
// golden guards the look; the silhouette's tilt is the check that the bank is
// visible: the same camera sees the straight flight's wings level.
TEST(GoldenGLTest, PlannedTurnShowsItsBank) {
  const fs::path dir = work_dir("turn_bank_files");
  const fs::path scene_path = dir / "turn.toml";
  {
    std::ofstream scene(scene_path);
    scene << "# 3 m straight, then 270° to the left on a 1.2 m radius, then out.\n";
    scene << "[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\n";
    for (int deg = 30; deg <= 270; deg += 30) {
      const double a = deg * 3.141592653589793 / 180;
      scene << "[[path.waypoint]]\nposition_m = [" << 1.2 - 1.2 * std::cos(a) << ", 0.0, "
            << 3 + 1.2 * std::sin(a) << "]\n";
    }
    scene << "[[path.waypoint]]\nposition_m = [-1.3, 0.0, 1.8]\n";
  }
  // Waypoints 0.63 m apart round a 1.2 m radius: the planner passes the
  // second 6.2 cm off, beyond the 5 cm a render holds a plan to; this
  // golden guards the look of a bank, so it flies the plan anyway.
  check_golden("turn_bank", scene_path, /*allow_misses=*/true);
  const double banked = silhouette_tilt_deg(read_png(golden_dir() / "turn_bank.png"));
  const double level = silhouette_tilt_deg(read_png(golden_dir() / "transparent_upstroke.png"));
  std::cout << "silhouette tilt: turning " << banked << "°, straight " << level << "°\n";
  EXPECT_LT(std::abs(level), 3.0);
  // Seen from behind (the follow camera rides with the heading), a left bank
  // drops the butterfly's left wing, on the image's left: the silhouette rises
  // to the right.
  EXPECT_LT(banked, -10.0);
}

}  // namespace
}  // namespace papilio::golden
