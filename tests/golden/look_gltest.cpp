// The look, measured (issue 10): the side view's butterfly is not a dark
// sliver. Frames 300, 600 and 900 of the default clip from the side camera
// (trail off), at 640x360: the butterfly's pixels are those the transparent
// render of the same frame covers; their mean luminance (linear Rec. 709
// from the sRGB PNG) against the whole frame's.
#include <cmath>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "golden_image.h"
#include "io/scene/scene_file.h"
#include "support/command_line.h"
#include "support/projection.h"

namespace papilio::golden {
namespace {

double linear(std::uint8_t c) {
  const double v = c / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double luminance(const papilio::Image& image, std::size_t pixel) {
  const std::uint8_t* p = &image.rgba[pixel * 4];
  return 0.2126 * linear(p[0]) + 0.7152 * linear(p[1]) + 0.0722 * linear(p[2]);
}

TEST(LookGLTest, SideViewButterflyIsNotDark) {
  const fs::path dir = testing::fresh_folder("golden", "look_side");
  const std::string common =
      " --quiet --camera side --size 640x360 --set camera.trail=false --frames 300,600,900";
  ASSERT_EQ(testing::run_papilio("render" + common + " --output " + (dir / "o_####.png").string())
                .exit_code,
            0);
  ASSERT_EQ(testing::run_papilio("render" + common + " --transparent --output " +
                                 (dir / "t_####.png").string())
                .exit_code,
            0);
  for (const char* frame : {"0300", "0600", "0900"}) {
    const papilio::Image opaque = read_png(dir / ("o_" + std::string(frame) + ".png"));
    const papilio::Image mask = read_png(dir / ("t_" + std::string(frame) + ".png"));
    ASSERT_EQ(opaque.rgba.size(), mask.rgba.size());
    double all = 0, body = 0;
    std::size_t n_body = 0;
    const std::size_t pixels = opaque.rgba.size() / 4;
    for (std::size_t i = 0; i < pixels; ++i) {
      const double y = luminance(opaque, i);
      all += y;
      if (mask.rgba[i * 4 + 3] > 128) {
        body += y;
        ++n_body;
      }
    }
    ASSERT_GT(n_body, 200u) << frame;  // the butterfly is in the frame, and not a sliver
    const double ratio = (body / n_body) / (all / pixels);
    std::cout << "side frame " << frame << ": butterfly " << n_body << " px, luminance ratio "
              << ratio << "\n";
    EXPECT_GE(ratio, 0.7) << frame;
  }
}

double mean_luminance(const papilio::Image& image) {
  double sum = 0;
  const std::size_t pixels = image.rgba.size() / 4;
  for (std::size_t i = 0; i < pixels; ++i) sum += luminance(image, i);
  return sum / static_cast<double>(pixels);
}

// render.exposure_ev scales the scene's radiance before the filmic curve: one
// stop up brightens the frame, one down darkens it, and the curve's shoulder
// compresses the step (a linear response would double the mean linear value).
TEST(LookGLTest, ExposureStopsPassThroughTheFilmicCurve) {
  const fs::path dir = testing::fresh_folder("golden", "look_exposure");
  double mean[3] = {};
  for (int ev = -1; ev <= 1; ++ev) {
    const std::string out = (dir / ("ev" + std::to_string(ev + 1) + "_####.png")).string();
    ASSERT_EQ(testing::run_papilio("render --quiet --size 320x180 --frames 300 --set "
                                   "render.exposure_ev=" +
                                   std::to_string(ev) + " --output " + out)
                  .exit_code,
              0);
    mean[ev + 1] = mean_luminance(read_png(dir / ("ev" + std::to_string(ev + 1) + "_0300.png")));
  }
  std::cout << "mean linear luminance at -1, 0, +1 EV: " << mean[0] << ", " << mean[1] << ", "
            << mean[2] << "\n";
  EXPECT_LT(mean[0], mean[1]);
  EXPECT_LT(mean[1], mean[2]);
  EXPECT_GT(mean[2] / mean[1], 1.2);  // a stop is a visible step
  EXPECT_LT(mean[2] / mean[1], 1.8);  // and the shoulder rolls it off
}

// Mean squared luminance step to the right-hand neighbour over the pixels
// `keep` picks: blur spreads an edge and so lowers it (a mean absolute step
// would not: it keeps an edge's total rise).
template <typename Keep>
double sharpness(const papilio::Image& image, Keep keep) {
  double sum = 0;
  std::size_t n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x + 1 < image.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * image.width + x;
      if (!keep(x, y, i)) continue;
      const double step = luminance(image, i + 1) - luminance(image, i);
      sum += step * step;
      ++n;
    }
  return n ? sum / static_cast<double>(n) : 0.0;
}

// camera.f_stop: focused on the butterfly, the butterfly stays sharp and the
// ground in front of the camera (a metre and more away) blurs.
TEST(LookGLTest, DepthOfFieldKeepsTheButterflySharpAndBlursTheGround) {
  const fs::path dir = testing::fresh_folder("golden", "look_dof");
  // On the checker: its edges are the detail to lose (the meadow's blades,
  // 16 offset copies of them, keep sharp edges of their own).
  const std::string common = " --quiet --size 640x360 --frames 300 --set environment.style=checker";
  for (const char* run : {"pinhole", "f2", "mask"}) {
    const std::string extra = std::string(run) == "f2"     ? " --set camera.f_stop=2"
                              : std::string(run) == "mask" ? " --transparent"
                                                           : "";
    ASSERT_EQ(testing::run_papilio("render" + common + extra + " --output " +
                                   (dir / (std::string(run) + ".png")).string())
                  .exit_code,
              0)
        << run;
  }
  const papilio::Image pinhole = read_png(dir / "pinhole.png");
  const papilio::Image lens = read_png(dir / "f2.png");
  const papilio::Image mask = read_png(dir / "mask.png");
  const auto on_butterfly = [&](int, int, std::size_t i) {
    return mask.rgba[i * 4 + 3] > 250 && mask.rgba[(i + 1) * 4 + 3] > 250;
  };
  const auto near_ground = [&](int, int y, std::size_t) { return y >= 3 * pinhole.height / 4; };
  const double butterfly = sharpness(lens, on_butterfly) / sharpness(pinhole, on_butterfly);
  const double ground = sharpness(lens, near_ground) / sharpness(pinhole, near_ground);
  std::cout << "f/2 against a pinhole: butterfly detail x" << butterfly << ", near ground x"
            << ground << "\n";
  EXPECT_GT(butterfly, 0.6);  // its wings reach a little out of the focus plane
  EXPECT_LT(ground, 0.3);
  EXPECT_GT(butterfly, 3 * ground);
}

// Where the sun's shadow of the body lands, against the frame: the follow
// view of frame 300 (t = 5 s, 1.1 m above the ground) shows it. The shadow is
// what the frame loses against the same frame without shadows; its
// darkness-weighted centre is compared with the projection (the frame's own
// camera, from its sidecar) of the point where the sun's ray through the body
// centre meets the ground.
TEST(LookGLTest, TheShadowLiesWhereTheSunCastsTheBody) {
  const fs::path dir = testing::fresh_folder("golden", "look_shadow");
  const std::string common = " --quiet --camera follow --size 640x360 --frames 300";
  ASSERT_EQ(testing::run_papilio("render" + common + " --sidecar --output " +
                                 (dir / "s_####.png").string())
                .exit_code,
            0);
  ASSERT_EQ(testing::run_papilio("render" + common + " --set environment.shadows=false --output " +
                                 (dir / "n_####.png").string())
                .exit_code,
            0);
  const papilio::Image shadowed = read_png(dir / "s_0300.png");
  const papilio::Image unshadowed = read_png(dir / "n_0300.png");
  double sum = 0, sx = 0, sy = 0;
  for (int y = 0; y < shadowed.height; ++y)
    for (int x = 0; x < shadowed.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * shadowed.width + x;
      const double drop = luminance(unshadowed, i) - luminance(shadowed, i);
      if (drop <= 0) continue;
      sum += drop;
      sx += drop * (x + 0.5);
      sy += drop * (y + 0.5);
    }
  ASSERT_GT(sum, 1.0) << "no shadow in the follow view";
  const glm::dvec2 measured(sx / sum, sy / sum);

  const nlohmann::json car = nlohmann::json::parse(testing::file_text(dir / "s_0300.json"));
  const auto& body = car["body_to_world"];
  const glm::dvec3 centre(body[0][3], body[1][3], body[2][3]);
  const io::SceneConfig scene = io::load_scene(std::nullopt, {});
  const glm::dvec3 to_sun = glm::normalize(glm::dvec3(scene.frame.sun.direction_to_sun));
  const double ground = scene.frame.environment.ground_height_m;
  const glm::dvec3 cast = centre - to_sun * ((centre.y - ground) / to_sun.y);
  const glm::dvec2 predicted = testing::project_to_pixel(car, cast);
  std::cout << "shadow centre: measured (" << measured.x << ", " << measured.y << ") px, cast ("
            << predicted.x << ", " << predicted.y << ") px\n";
  EXPECT_LT(glm::length(measured - predicted), 4.0);
}

}  // namespace
}  // namespace papilio::golden
