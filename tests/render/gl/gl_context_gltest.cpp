// Each backend gives a GL 3.3+ core context on llvmpipe that draws real
// pixels: a flat-coloured square lands with its colour where it should.

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "render/gl/gl_context.h"
#include "render/renderer.h"
#include "render/test_scenes.h"

namespace papilio::render {
namespace {

using testing::pixel;
using testing::srgb_byte;

void expect_core_context_on_llvmpipe(GlBackend backend) {
  const std::unique_ptr<GlContext> context = create_gl_context(backend);
  ASSERT_NE(context, nullptr);
  EXPECT_EQ(context->backend_name(), to_string(backend));
  EXPECT_FALSE(context->renderer().empty());
  EXPECT_NE(context->renderer().find("llvmpipe"), std::string::npos) << context->renderer();
  EXPECT_NE(context->version().find("Core Profile"), std::string::npos) << context->version();
  const int major = context->version().empty() ? 0 : context->version()[0] - '0';
  EXPECT_GE(major, 3) << context->version();
}

// A red square filling the middle half of an opaque frame: the centre is the
// square's exact sRGB colour, a corner is background (sky), not black.
void expect_draws_real_pixels(GlBackend backend) {
  const std::unique_ptr<GlContext> context = create_gl_context(backend);
  const glm::vec4 red_linear{0.8f, 0.1f, 0.05f, 1.0f};
  const scene::Model model = testing::square_model(1.0f, red_linear);
  scene::FrameDrawList frame;
  testing::make_lighting_flat(frame);
  frame.environment.sky_zenith_linear = frame.environment.sky_horizon_linear =
      glm::vec3(0.0f, 0.0f, 0.5f);  // ambient is then blue-only: keep the square flat by
  frame.sun.ambient = 0.0f;         // lighting it with a white sun straight from above
  frame.sun.intensity = 3.14159265f;
  frame.sun.color_linear = glm::vec3(1.0f);
  frame.sun.direction_to_sun = {0.0f, 1.0f, 0.0f};
  frame.camera = testing::top_down_camera(2.0f, glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f));
  frame.camera.far_m = 10.0f;
  frame.environment.ground_height_m = -20.0f;  // beyond the far plane: sky only around it
  frame.items.push_back({0, glm::mat4(1.0f)});

  Renderer renderer(*context, model, {64, 64, 4});
  const papilio::Image image = renderer.render(frame);
  ASSERT_EQ(image.width, 64);
  ASSERT_EQ(image.rgba.size(), 64u * 64u * 4u);
  const std::uint8_t* centre = pixel(image, 32, 32);
  EXPECT_NEAR(centre[0], srgb_byte(red_linear.r), 1);
  EXPECT_NEAR(centre[1], srgb_byte(red_linear.g), 1);
  EXPECT_NEAR(centre[2], srgb_byte(red_linear.b), 1);
  EXPECT_EQ(centre[3], 255);
  const std::uint8_t* corner = pixel(image, 2, 2);
  EXPECT_EQ(corner[0], 0);
  EXPECT_EQ(corner[1], 0);
  EXPECT_NEAR(corner[2], srgb_byte(0.5f), 1);  // the sky's horizon/zenith blue
  EXPECT_EQ(corner[3], 255);
}

TEST(OsmesaContextGLTest, CreatesCoreContextOnLlvmpipe) {
  expect_core_context_on_llvmpipe(GlBackend::osmesa);
}
TEST(EglContextGLTest, CreatesCoreContextOnLlvmpipe) {
  expect_core_context_on_llvmpipe(GlBackend::egl);
}
TEST(OsmesaContextGLTest, DrawsRealPixels) { expect_draws_real_pixels(GlBackend::osmesa); }
TEST(EglContextGLTest, DrawsRealPixels) { expect_draws_real_pixels(GlBackend::egl); }

// Both backends alive in one process: each renders correctly after the other.
TEST(MixedContextsGLTest, BackendsCoexistInOneProcess) {
  expect_draws_real_pixels(GlBackend::egl);
  expect_draws_real_pixels(GlBackend::osmesa);
  expect_draws_real_pixels(GlBackend::egl);
}

TEST(GlBackendNameGLTest, ParsesKnownNamesAndRejectsOthers) {
  EXPECT_EQ(parse_gl_backend("osmesa"), GlBackend::osmesa);
  EXPECT_EQ(parse_gl_backend("egl"), GlBackend::egl);
  EXPECT_THROW(parse_gl_backend("vulkan"), InputError);
}

}  // namespace
}  // namespace papilio::render
