// The EXR data passes (Renderer::render_data) against geometry: a 1 m square,
// turned 20 degrees, seen from 2 m above, over a ground 0.5 m below it, moving 0.1 m between
// frames (and seen one frame earlier by a camera 5 cm aside). Distance is the
// ray's length to the surface, motion the difference of the surface point's
// projections now and next (or previous and now), the mattes the share of
// each pixel's MSAA samples.
#include <array>
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "render/gl/gl_context.h"
#include "render/renderer.h"
#include "render/test_scenes.h"

namespace papilio::render {
namespace {

constexpr int kSize = 96;
constexpr float kSquareId = 1.5f, kGroundId = -2.25f;  // any normal floats serve as ids

struct Scene {
  scene::FrameDrawList frame;
  DataPassInput input;
  DataPasses out;
};

Scene square_over_ground(bool transparent) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  Scene s;
  s.frame.camera =
      testing::top_down_camera(2.0f, glm::perspective(glm::radians(40.0f), 1.0f, 0.1f, 10.0f));
  s.frame.camera.far_m = 10.0f;
  s.frame.environment.ground_height_m = -0.5f;
  s.frame.environment.style = scene::EnvironmentStyle::checker;  // a bare plane: no plants
  s.frame.environment.transparent = transparent;
  // Turned 20 degrees, so its outline crosses pixels at a slant.
  const glm::mat4 turned = glm::rotate(glm::mat4(1.0f), glm::radians(20.0f), glm::vec3(0, 1, 0));
  s.frame.items.push_back({0, turned});
  s.input.next_world_to_clip = s.frame.camera.projection * s.frame.camera.view;
  s.input.next_model_to_world = {glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0.0f, 0.0f)) *
                                 turned};
  // One frame earlier the square was 5 cm back and 3 cm aside, and the
  // camera elsewhere, so even the still ground moved on screen.
  s.input.previous_world_to_clip = s.frame.camera.projection * s.frame.camera.view *
                                   glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, 0.05f));
  s.input.previous_model_to_world = {
      glm::translate(glm::mat4(1.0f), glm::vec3(-0.05f, 0.0f, 0.03f)) * turned};
  s.input.previous_motion = true;
  s.input.item_matte_id = {kSquareId};
  s.input.ground_matte_id = kGroundId;
  Renderer renderer(*context, model, {kSize, kSize, 4});
  renderer.render_data(s.frame, s.input, s.out);
  return s;
}

// Ranks 0..5 of a pixel as (id, coverage) pairs, from the three matte images.
std::array<float, 12> ranks_at(const DataPasses& d, int x, int y) {
  std::array<float, 12> r{};
  for (int k = 0; k < 3; ++k)
    for (int c = 0; c < 4; ++c) r[static_cast<std::size_t>(4 * k + c)] = d.mattes[k].pixel(x, y)[c];
  return r;
}

// The world point a pixel centre (x right, y down) sees on the plane y = height.
glm::dvec3 seen_on_plane(const scene::FrameDrawList& f, double x, double y, double height) {
  const glm::dmat4 to_world = glm::inverse(glm::dmat4(f.camera.projection * f.camera.view));
  const double nx = 2.0 * x / kSize - 1.0, ny = 1.0 - 2.0 * y / kSize;
  glm::dvec4 a = to_world * glm::dvec4(nx, ny, -1.0, 1.0),
             b = to_world * glm::dvec4(nx, ny, 1.0, 1.0);
  const glm::dvec3 p = glm::dvec3(a) / a.w, q = glm::dvec3(b) / b.w;
  return p + (q - p) * ((height - p.y) / (q.y - p.y));
}

glm::dvec2 window_px(const glm::mat4& world_to_clip, glm::dvec3 p) {
  const glm::dvec4 c = glm::dmat4(world_to_clip) * glm::dvec4(p, 1.0);
  return {(c.x / c.w * 0.5 + 0.5) * kSize, (c.y / c.w * 0.5 + 0.5) * kSize};  // y up
}

TEST(DataPassGLTest, DistanceAndMotionAreTheGeometrys) {
  const Scene s = square_over_ground(false);
  const glm::mat4 now = s.frame.camera.projection * s.frame.camera.view;
  int checked = 0;
  for (const auto& [x, y] : {std::pair{48, 48}, std::pair{40, 55}, std::pair{60, 35},
                             std::pair{3, 3}, std::pair{90, 50}}) {
    const float* d = s.out.depth_motion.pixel(x, y);
    const std::array<float, 12> m = ranks_at(s.out, x, y);
    const bool on_square = m[0] == kSquareId;
    const glm::dvec3 p = seen_on_plane(s.frame, x + 0.5, y + 0.5, on_square ? 0.0 : -0.5);
    SCOPED_TRACE(std::to_string(x) + "," + std::to_string(y) + (on_square ? " square" : " ground"));
    EXPECT_NEAR(d[0], glm::distance(p, glm::dvec3(s.frame.camera.position_m)), 1e-3);
    // The square moves 0.1 m along x; the ground stands still.
    const glm::dvec3 next = on_square ? p + glm::dvec3(0.1, 0.0, 0.0) : p;
    const glm::dvec2 motion = window_px(s.input.next_world_to_clip, next) - window_px(now, p);
    EXPECT_NEAR(d[1], motion.x, 0.25);
    EXPECT_NEAR(d[2], motion.y, 0.25);
    if (on_square) {
      EXPECT_GT(std::abs(d[1]) + std::abs(d[2]), 2.0f) << "the square moves";
    }
    const float* from = s.out.previous_motion.pixel(x, y);
    const glm::dvec3 before = on_square ? p + glm::dvec3(-0.05, 0.0, 0.03) : p;
    const glm::dvec2 previous =
        window_px(now, p) - window_px(s.input.previous_world_to_clip, before);
    EXPECT_NEAR(from[0], previous.x, 0.25);
    EXPECT_NEAR(from[1], previous.y, 0.25);
    EXPECT_GT(std::abs(from[0]) + std::abs(from[1]), 1.0f) << "the camera moved";
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  EXPECT_EQ(ranks_at(s.out, 48, 48)[0], kSquareId);
  EXPECT_EQ(ranks_at(s.out, 2, 2)[0], kGroundId);
}

TEST(DataPassGLTest, MatteCoverageSumsToOneRankedHighestFirst) {
  const Scene s = square_over_ground(false);
  int edges = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const std::array<float, 12> m = ranks_at(s.out, x, y);
      double sum = 0;
      for (int k = 0; k < 6; ++k) {
        sum += m[2 * k + 1];
        if (k > 0) {
          EXPECT_LE(m[2 * k + 1], m[2 * k - 1]);
        }
        if (m[2 * k + 1] > 0) {
          EXPECT_TRUE(m[2 * k] == kSquareId || m[2 * k] == kGroundId);
        }
      }
      EXPECT_NEAR(sum, 1.0, 1e-3) << x << "," << y;
      if (m[1] < 1.0f) ++edges;
    }
  // The square's outline crosses about 4 x 40 pixels, each shared by both ids.
  EXPECT_GT(edges, 60);
}

TEST(DataPassGLTest, TransparentHasNoGroundAndNothingElsewhere) {
  const Scene s = square_over_ground(true);
  const std::array<float, 12> corner = ranks_at(s.out, 2, 2);
  EXPECT_EQ(corner[1], 0.0f);
  EXPECT_EQ(corner[0], 0.0f);
  EXPECT_EQ(s.out.depth_motion.pixel(2, 2)[0], 1e10f);  // Blender's background Z
  EXPECT_EQ(ranks_at(s.out, 48, 48)[0], kSquareId);
  EXPECT_EQ(ranks_at(s.out, 48, 48)[1], 1.0f);
}

// The meadow's plants stand in front of the ground in the data passes too:
// seen from grass height, many pixels are nearer than the ground plane they
// show, and they carry the ground's matte (the plants belong to it).
TEST(DataPassGLTest, MeadowPlantsStandInFrontOfTheGround) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(1.0f));
  scene::FrameDrawList frame;
  frame.environment.ground_height_m = 0.0f;
  frame.camera.position_m = {0.3f, 0.12f, 0.1f};
  frame.camera.view = glm::lookAt(frame.camera.position_m, glm::vec3(0.3f, 0.0f, 3.0f),
                                  glm::vec3(0.0f, 1.0f, 0.0f));
  frame.camera.projection = glm::perspective(frame.camera.vertical_fov_rad, 1.0f,
                                             frame.camera.near_m, frame.camera.far_m);
  DataPassInput input;
  input.next_world_to_clip = frame.camera.projection * frame.camera.view;
  input.previous_world_to_clip = input.next_world_to_clip;
  input.ground_matte_id = kGroundId;
  Renderer renderer(*context, model, {kSize, kSize, 4});
  DataPasses out;
  renderer.render_data(frame, input, out);
  int in_front = 0;
  for (int y = kSize / 2; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const glm::dvec3 ground = seen_on_plane(frame, x + 0.5, y + 0.5, 0.0);
      const double plane_m = glm::distance(ground, glm::dvec3(frame.camera.position_m));
      const float z = out.depth_motion.pixel(x, y)[0];
      EXPECT_LE(z, plane_m + 1e-3) << x << "," << y;  // nothing behind the ground
      if (z < plane_m - 0.01) {
        ++in_front;
        EXPECT_EQ(ranks_at(out, x, y)[0], kGroundId);
      }
      EXPECT_NEAR(ranks_at(out, x, y)[1] + ranks_at(out, x, y)[3] + ranks_at(out, x, y)[5], 1.0,
                  1e-3);
    }
  EXPECT_GT(in_front, 200) << "no plant in the depth pass";
}

}  // namespace
}  // namespace papilio::render
