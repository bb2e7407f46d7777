// The butterfly's surfaces (scene::Surface): a wing lets the sun through from
// behind and a plain surface does not; the body's fur brightens its rim. A
// square seen from above, lit only by a sun below it (no sky fill), linear
// output (tone curve off).
#include <cmath>

#include <gtest/gtest.h>

#include "render/gl/gl_context.h"
#include "render/renderer.h"
#include "render/test_scenes.h"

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

// The studio's fill and rim light a surface as the sun does (Lambert, 1/pi),
// and glow through a wing from behind; nothing when their radiance is zero.
TEST(SurfaceGLTest, ExtraLightsShadeLikeTheSunWithoutAShadow) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(0.8f, 0.6f, 0.2f, 1.0f));
  scene::FrameDrawList frame;
  testing::make_lighting_flat(frame);
  frame.sun.ambient = 0.0f;
  frame.sun.intensity = 0.0f;
  frame.camera = testing::top_down_camera(2.0f, glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f));
  frame.camera.far_m = 10.0f;
  frame.environment.ground_height_m = -20.0f;
  // From above at 60° off the normal, radiance pi: the face shows albedo x cos 60°.
  frame.extra_lights[0] = {glm::vec3(std::sin(1.0471976f), std::cos(1.0471976f), 0.0f),
                           glm::vec3(3.14159265f)};
  // From straight below, radiance pi: a wing lets 0.45 of it through.
  frame.extra_lights[1] = {glm::vec3(0.0f, -1.0f, 0.0f), glm::vec3(3.14159265f)};
  for (const scene::Surface surface : {scene::Surface::plain, scene::Surface::wing}) {
    frame.items = {{0, glm::mat4(1.0f), surface}};
    Renderer renderer(*context, model, {64, 64, 4});
    const papilio::Image image = renderer.render(frame);
    const std::uint8_t* p = testing::pixel(image, 32, 32);
    const float through = surface == scene::Surface::wing ? 0.45f : 0.0f;
    EXPECT_NEAR(p[0], testing::srgb_byte(0.8f * (0.5f + through)), 2);
    EXPECT_NEAR(p[1], testing::srgb_byte(0.6f * (0.5f + through)), 2);
    EXPECT_NEAR(p[2], testing::srgb_byte(0.2f * (0.5f + through)), 2);
  }
}

// A small square (the "wing") 0.2 m above a large one (the "body"), the sun
// at 45 degrees: the small one's shadow is its own outline moved 0.2 m away
// from the sun along x. Seen from straight above, linear output.
struct ShadowOnItself {
  papilio::Image image;
  scene::FrameDrawList frame;
};
ShadowOnItself square_over_square(bool shadows, bool transparent) {
  const auto context = create_gl_context(GlBackend::osmesa);
  scene::Model model = testing::square_model(1.0f, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  model.meshes.push_back(testing::square_mesh(0.2f, 0));
  ShadowOnItself s;
  scene::FrameDrawList& frame = s.frame;
  testing::make_lighting_flat(frame);
  frame.sun.ambient = 0.2f;
  frame.sun.intensity = 3.14159265f;
  frame.sun.color_linear = glm::vec3(1.0f);
  frame.sun.direction_to_sun = {1.0f, 1.0f, 0.0f};
  frame.camera = testing::top_down_camera(2.0f, glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f));
  frame.camera.far_m = 10.0f;
  frame.environment.ground_height_m = -20.0f;  // beyond the far plane
  frame.environment.shadows = shadows;
  frame.environment.transparent = transparent;
  frame.items.push_back({0, glm::mat4(1.0f), scene::Surface::body});
  frame.items.push_back(
      {1, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.2f, 0.0f)), scene::Surface::wing});
  Renderer renderer(*context, model, {128, 128, 4});
  s.image = renderer.render(frame);
  return s;
}

// Pixel (x right, y down) where the top-down camera sees a world point.
glm::dvec2 seen_at(const scene::FrameDrawList& frame, glm::vec3 world_m, int size_px) {
  const glm::vec4 clip = frame.camera.projection * frame.camera.view * glm::vec4(world_m, 1.0f);
  return {(clip.x / clip.w * 0.5 + 0.5) * size_px, (0.5 - clip.y / clip.w * 0.5) * size_px};
}

TEST(SurfaceGLTest, TheWingShadowsTheBodyWhereTheSunCastsIt) {
  for (const bool transparent : {false, true}) {
    SCOPED_TRACE(transparent ? "transparent" : "over the sky");
    const ShadowOnItself lit = square_over_square(true, transparent);
    const ShadowOnItself unlit = square_over_square(false, transparent);
    // Sun 45 degrees up: Lambert cos 45 plus the sky's 0.2; in shadow, the sky alone.
    const int sunlit = testing::srgb_byte(0.5f * (0.70710678f + 0.2f));
    const int shadowed = testing::srgb_byte(0.5f * 0.2f);
    // The shadow spans x in [-0.3, -0.1], z in [-0.1, 0.1] on the body.
    const glm::dvec2 lo = seen_at(lit.frame, {-0.3f, 0.0f, -0.1f}, 128);
    const glm::dvec2 hi = seen_at(lit.frame, {-0.1f, 0.0f, 0.1f}, 128);
    const glm::dvec2 box_min = glm::min(lo, hi), box_max = glm::max(lo, hi);
    double sum = 0, sx = 0, sy = 0;
    int acne = 0, missing = 0;
    // The body's pixels (it spans 32..96), leaving out its edge and what the
    // wing covers (x and z in [-0.1, 0.1]).
    for (int y = 36; y < 92; ++y)
      for (int x = 36; x < 92; ++x) {
        const glm::dvec2 p(x + 0.5, y + 0.5);
        const glm::dvec2 w0 = seen_at(lit.frame, {-0.11f, 0.0f, -0.11f}, 128);
        const glm::dvec2 w1 = seen_at(lit.frame, {0.11f, 0.0f, 0.11f}, 128);
        if (glm::all(glm::greaterThan(p, glm::min(w0, w1))) &&
            glm::all(glm::lessThan(p, glm::max(w0, w1))))
          continue;
        const int value = testing::pixel(lit.image, x, y)[0];
        EXPECT_EQ(testing::pixel(unlit.image, x, y)[0], testing::pixel(unlit.image, 40, 40)[0]);
        const bool inside = glm::all(glm::greaterThan(p, box_min + 2.0)) &&
                            glm::all(glm::lessThan(p, box_max - 2.0));
        const bool outside = !glm::all(glm::greaterThan(p, box_min - 2.0)) ||
                             !glm::all(glm::lessThan(p, box_max + 2.0));
        if (inside && std::abs(value - shadowed) > 2) ++missing;
        if (outside && std::abs(value - sunlit) > 2) ++acne;
        const double drop = testing::pixel(unlit.image, x, y)[0] - value;
        if (drop > 0) {
          sum += drop;
          sx += drop * p.x;
          sy += drop * p.y;
        }
      }
    EXPECT_EQ(missing, 0) << "pixels in the cast shadow that the sun still lights";
    EXPECT_EQ(acne, 0) << "pixels away from the shadow that are not sunlit (shadow acne)";
    ASSERT_GT(sum, 0.0) << "no shadow on the body";
    const glm::dvec2 centre(sx / sum, sy / sum);
    const glm::dvec2 predicted = 0.5 * (box_min + box_max);
    EXPECT_LT(glm::length(centre - predicted), 1.0)
        << "shadow centre (" << centre.x << ", " << centre.y << ") px, cast (" << predicted.x
        << ", " << predicted.y << ") px";
    EXPECT_EQ(testing::pixel(unlit.image, 40, 40)[0], sunlit);
  }
}

}  // namespace
}  // namespace papilio::render
