// Analytic image tests: where a point lands and how much area a square covers
// follow from the camera matrices, not from a stored image.

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render/test_scenes.h"
#include "support/alpha_coverage.h"

namespace papilio::render {
namespace {

using Coverage = papilio::testing::AlphaCoverage;

Coverage measure_coverage(const papilio::Image& image) {
  return papilio::testing::alpha_coverage(image);
}

scene::FrameDrawList transparent_flat_frame(const scene::CameraView& camera) {
  scene::FrameDrawList frame;
  testing::make_lighting_flat(frame);
  frame.environment.transparent = true;
  frame.camera = camera;
  return frame;
}

TEST(ProjectionGLTest, SmallQuadLandsWhereProjectionViewModelPutsIt) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(0.02f, {0.9f, 0.9f, 0.2f, 1.0f});
  const int width = 320;
  const int height = 200;
  scene::CameraView camera;
  camera.position_m = {0.4f, 0.5f, -1.5f};
  camera.view = glm::lookAt(camera.position_m, glm::vec3(0.0f), glm::vec3(0, 1, 0));
  camera.projection = glm::perspective(0.7f, static_cast<float>(width) / height, 0.05f, 50.0f);
  Renderer renderer(*context, model, {width, height, 4});

  // A few off-centre placements, each tilted to face the camera roughly.
  const glm::vec3 places[] = {{0.0f, 0.0f, 0.0f}, {0.25f, 0.1f, 0.3f}, {-0.3f, -0.15f, 0.1f}};
  for (const glm::vec3& place : places) {
    SCOPED_TRACE("place " + std::to_string(place.x) + "," + std::to_string(place.y));
    scene::FrameDrawList frame = transparent_flat_frame(camera);
    const glm::mat4 model_to_world =
        glm::rotate(glm::translate(glm::mat4(1.0f), place), -1.2f, glm::vec3(1, 0, 0));
    frame.items.push_back({0, model_to_world});
    const glm::vec4 clip = camera.projection * camera.view * model_to_world * glm::vec4(0, 0, 0, 1);
    const double expected_x = (clip.x / clip.w * 0.5 + 0.5) * width;
    const double expected_y = (1.0 - (clip.y / clip.w * 0.5 + 0.5)) * height;

    const Coverage c = measure_coverage(renderer.render(frame));
    ASSERT_GT(c.area_px, 4.0) << "quad not visible at " << place.x << "," << place.y << ","
                              << place.z;
    EXPECT_NEAR(c.x_px, expected_x, 1.0);
    EXPECT_NEAR(c.y_px, expected_y, 1.0);
  }
}

TEST(ProjectionGLTest, ImageTopIsCameraUpAndRightIsCameraRight) {
  // Guards the readback flip: world +z is image up in this camera.
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(0.2f, {1.0f, 1.0f, 1.0f, 1.0f});
  scene::FrameDrawList frame = transparent_flat_frame(
      testing::top_down_camera(3.0f, glm::ortho(-1.0f, 1.0f, -1.0f, 1.0f, 0.1f, 10.0f)));
  frame.items.push_back({0, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 0.5f))});
  Renderer renderer(*context, model, {100, 100, 0});
  const Coverage c = measure_coverage(renderer.render(frame));
  EXPECT_NEAR(c.x_px, 50.0, 0.5);
  EXPECT_NEAR(c.y_px, 25.0, 0.5);  // z = +0.5 of a [-1, 1] view: a quarter down
}

TEST(AreaGLTest, SquareFromAboveOrthographicCoversPredictedArea) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const float side_m = 1.0f;
  const scene::Model model = testing::square_model(side_m, {0.5f, 0.5f, 0.5f, 1.0f});
  const float half_height_m = 2.0f;
  const int size_px = 256;
  scene::FrameDrawList frame = transparent_flat_frame(testing::top_down_camera(
      5.0f, glm::ortho(-half_height_m, half_height_m, -half_height_m, half_height_m, 0.1f, 20.0f)));
  frame.items.push_back(
      {0, glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0, 1, 0))});  // not pixel-aligned
  Renderer renderer(*context, model, {size_px, size_px, 4});
  const double px_per_m = size_px / (2.0 * half_height_m);
  const double expected = side_m * side_m * px_per_m * px_per_m;  // 4096 px
  EXPECT_NEAR(measure_coverage(renderer.render(frame)).area_px, expected, 0.01 * expected);
}

TEST(AreaGLTest, SquareFromAbovePerspectiveCoversPredictedArea) {
  const auto context = create_gl_context(GlBackend::egl);
  const float side_m = 0.5f;
  const float height_m = 2.0f;
  const float fov_rad = 0.8f;
  const int size_px = 240;
  const scene::Model model = testing::square_model(side_m, {0.5f, 0.5f, 0.5f, 1.0f});
  scene::FrameDrawList frame = transparent_flat_frame(
      testing::top_down_camera(height_m, glm::perspective(fov_rad, 1.0f, 0.1f, 20.0f)));
  frame.items.push_back({0, glm::mat4(1.0f)});
  Renderer renderer(*context, model, {size_px, size_px, 4});
  const double px_per_m = size_px / (2.0 * height_m * std::tan(fov_rad / 2.0));
  const double expected = side_m * side_m * px_per_m * px_per_m;
  EXPECT_NEAR(measure_coverage(renderer.render(frame)).area_px, expected, 0.02 * expected);
}

}  // namespace
}  // namespace papilio::render
