// The meadow's plants are drawn at one sample a pixel, so they antialias their
// own outlines (plant.geom, plant.frag). Measured against the same view
// rendered 4x larger and box-filtered down: a low camera sees tufts and
// flowers against the smooth sky, where the only thing the two resolutions
// disagree on is how the outlines cover the pixels.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "render/gl/gl_context.h"
#include "render/renderer.h"
#include "render/test_scenes.h"

namespace papilio::render {
namespace {

papilio::Image meadow_at_grass_height(int width_px, int height_px) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(1.0f));
  scene::FrameDrawList frame;
  frame.environment.style = scene::EnvironmentStyle::meadow;
  frame.environment.ground_height_m = 0.0f;
  // 12 cm up, looking level: the taller plants stand against the sky.
  frame.camera.position_m = {0.3f, 0.12f, 0.1f};
  frame.camera.view = glm::lookAt(frame.camera.position_m, glm::vec3(0.3f, 0.12f, 5.0f),
                                  glm::vec3(0.0f, 1.0f, 0.0f));
  frame.camera.projection = glm::perspective(
      frame.camera.vertical_fov_rad, static_cast<float>(width_px) / static_cast<float>(height_px),
      frame.camera.near_m, frame.camera.far_m);
  Renderer renderer(*context, model, {width_px, height_px, 0});
  return renderer.render(frame);
}

TEST(PlantGLTest, OutlinesMatchARenderFourTimesFinerBoxFilteredDown) {
  const int w = 240, h = 135, k = 4;
  const papilio::Image image = meadow_at_grass_height(w, h);
  const papilio::Image fine = meadow_at_grass_height(k * w, k * h);
  // Above the horizon (the upper half of a level view): sky and plants only.
  double squared = 0;
  int plant_pixels = 0, off_by_more_than_16 = 0;
  for (int y = 0; y < h / 2 - 2; ++y)
    for (int x = 0; x < w; ++x) {
      double reference = 0;
      bool touched = false;
      for (int dy = 0; dy < k; ++dy)
        for (int dx = 0; dx < k; ++dx) {
          const std::uint8_t* p = testing::pixel(fine, k * x + dx, k * y + dy);
          reference += p[1];
          // Plants are greener than the sky is blue; the sky is bluer than green.
          touched = touched || p[2] < p[1];
        }
      reference /= k * k;
      if (!touched) continue;
      ++plant_pixels;
      const double error = testing::pixel(image, x, y)[1] - reference;
      squared += error * error;
      if (std::fabs(error) > 16) ++off_by_more_than_16;
    }
  ASSERT_GT(plant_pixels, 200) << "the view shows too little of the plants against the sky";
  const double rms = std::sqrt(squared / plant_pixels);
  std::printf("plant pixels %d, green RMS against the 4x reference %.2f, off by > 16: %d\n",
              plant_pixels, rms, off_by_more_than_16);
  // Measured: 5.8 with the coverage, 20.3 with every fragment opaque (what
  // one sample a pixel gives without it).
  EXPECT_LT(rms, 10.0);
}

}  // namespace
}  // namespace papilio::render
