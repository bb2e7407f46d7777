// environment.transparent: no sky or ground, alpha 0 where nothing is,
// 255 on the opaque object, straight (not darkened) colour at MSAA edges.

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render/test_scenes.h"

namespace papilio::render {
namespace {

using testing::pixel;
using testing::srgb_byte;

TEST(TransparentGLTest, EmptyIsAlphaZeroObjectIsOpaqueEdgesKeepTheirColour) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const glm::vec4 color{0.2f, 0.6f, 0.9f, 1.0f};
  const scene::Model model = testing::square_model(1.0f, color);
  scene::FrameDrawList frame;
  testing::make_lighting_flat(frame);
  frame.environment.transparent = true;
  frame.camera = testing::top_down_camera(3.0f, glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f));
  // Rotated so its edges cross pixels at all coverages.
  frame.items.push_back({0, glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0))});
  Renderer renderer(*context, model, {96, 96, 4});
  const papilio::Image image = renderer.render(frame);

  const std::uint8_t* corner = pixel(image, 1, 1);
  EXPECT_EQ(corner[0], 0);
  EXPECT_EQ(corner[1], 0);
  EXPECT_EQ(corner[2], 0);
  EXPECT_EQ(corner[3], 0);
  const std::uint8_t* centre = pixel(image, 48, 48);
  EXPECT_EQ(centre[3], 255);
  EXPECT_NEAR(centre[0], srgb_byte(color.r), 1);
  EXPECT_NEAR(centre[1], srgb_byte(color.g), 1);
  EXPECT_NEAR(centre[2], srgb_byte(color.b), 1);

  int edge_pixels = 0;
  int worst = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = pixel(image, x, y);
      if (p[3] == 0 || p[3] == 255) continue;
      ++edge_pixels;
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(p[c] - centre[c]));
    }
  }
  EXPECT_GT(edge_pixels, 20);
  // Un-premultiplying 8-bit values of small coverage loses a little precision.
  EXPECT_LE(worst, 4) << "edge colours differ from the surface by up to " << worst;
}

TEST(TransparentGLTest, WithoutMsaaAlphaIsBinary) {
  const auto context = create_gl_context(GlBackend::egl);
  const scene::Model model = testing::square_model(1.0f, {1.0f, 0.0f, 0.0f, 1.0f});
  scene::FrameDrawList frame;
  testing::make_lighting_flat(frame);
  frame.environment.transparent = true;
  frame.camera = testing::top_down_camera(3.0f, glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f));
  frame.items.push_back({0, glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 1, 0))});
  Renderer renderer(*context, model, {64, 64, 0});
  EXPECT_EQ(renderer.samples(), 0);
  const papilio::Image image = renderer.render(frame);
  int opaque = 0;
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    ASSERT_TRUE(image.rgba[i] == 0 || image.rgba[i] == 255) << int(image.rgba[i]);
    opaque += image.rgba[i] == 255;
  }
  EXPECT_NEAR(opaque, 32 * 32, 0.03 * 32 * 32);
}

}  // namespace
}  // namespace papilio::render
