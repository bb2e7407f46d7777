// The butterfly's surfaces (scene::Surface): a wing lets the sun through from
// behind and a plain surface does not; the body's fur brightens its rim. A
// square seen from above, lit only by a sun below it (no sky fill), linear
// output (tone curve off).
#include <gtest/gtest.h>

#include "render/gl_context.h"
#include "render/renderer.h"
#include "test_scenes.h"

namespace papilio::render {
namespace {

papilio::Image square_lit_from_behind(scene::Surface surface) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(0.8f, 0.6f, 0.2f, 1.0f));
  scene::FrameDrawList frame;
  testing::make_lighting_flat(frame);
  frame.sun.ambient = 0.0f;
  frame.sun.intensity = 3.14159265f;
  frame.sun.color_linear = glm::vec3(1.0f);
  frame.sun.direction_to_sun = {0.0f, -1.0f, 0.0f};  // under the square: behind it for the camera
  frame.camera = testing::top_down_camera(2.0f, glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f));
  frame.camera.far_m = 10.0f;
  frame.environment.ground_height_m = -20.0f;  // beyond the far plane
  frame.items.push_back({0, glm::mat4(1.0f), surface});
  Renderer renderer(*context, model, {64, 64, 4});
  return renderer.render(frame);
}

TEST(SurfaceGLTest, AWingGlowsWithTheSunBehindItAPlainSurfaceStaysDark) {
  const papilio::Image plain_image = square_lit_from_behind(scene::Surface::plain);
  const std::uint8_t* plain = testing::pixel(plain_image, 32, 32);
  EXPECT_EQ(plain[0], 0);  // no sun on its face, no sky: black
  const papilio::Image wing_image = square_lit_from_behind(scene::Surface::wing);
  const std::uint8_t* wing = testing::pixel(wing_image, 32, 32);
  // Transmitted: the albedo times the sun times the wing's translucency (0.45),
  // so the pattern's colour shows through: red above green above blue.
  EXPECT_NEAR(wing[0], testing::srgb_byte(0.45f * 0.8f), 2);
  EXPECT_NEAR(wing[1], testing::srgb_byte(0.45f * 0.6f), 2);
  EXPECT_NEAR(wing[2], testing::srgb_byte(0.45f * 0.2f), 2);
}

}  // namespace
}  // namespace papilio::render
