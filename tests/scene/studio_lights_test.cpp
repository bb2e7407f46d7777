// The studio's three-point light stands round the camera, whatever the camera.
#include "scene/studio_lights.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/frame_builder.h"
#include "toy_model.h"

namespace papilio::scene {
namespace {

struct Axes {
  glm::vec3 right, up, back;  // the camera's, in world space
};
Axes axes_of(const glm::mat4& view) {
  return {{view[0][0], view[1][0], view[2][0]},
          {view[0][1], view[1][1], view[2][1]},
          {view[0][2], view[1][2], view[2][2]}};
}

TEST(StudioLights, KeyFrontLeftFillRightRimBehindForAnyCamera) {
  const glm::vec3 subject(2.0f, -1.0f, 5.0f);
  // Level, from above at 60°, from below, and from the side.
  for (const glm::vec3 eye : {glm::vec3(2.0f, -1.0f, 4.0f), glm::vec3(2.0f, 0.7f, 4.0f),
                              glm::vec3(2.0f, -1.5f, 4.2f), glm::vec3(0.8f, -0.8f, 5.1f)}) {
    FrameDrawList f;
    f.camera.view = glm::lookAt(eye, subject, glm::vec3(0.0f, 1.0f, 0.0f));
    f.sun.intensity = 4.0f;
    place_studio_lights(f);
    const Axes a = axes_of(f.camera.view);
    // Lights stand on the floor round the set: "in front" and "behind" are
    // level directions, whatever the camera's tilt.
    const glm::vec3 back = glm::normalize(glm::vec3(a.back.x, 0.0f, a.back.z));
    const glm::vec3 key = glm::normalize(f.sun.direction_to_sun);
    const glm::vec3 fill = f.extra_lights[0].direction_to_light;
    const glm::vec3 rim = f.extra_lights[1].direction_to_light;
    EXPECT_NEAR(glm::length(fill), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(rim), 1.0f, 1e-5f);
    // The key lights the side the camera sees, from its left and above the
    // horizon (so its shadow falls on the floor).
    EXPECT_GT(glm::dot(key, back), 0.2f);
    EXPECT_LT(glm::dot(key, a.right), -0.2f);
    EXPECT_NEAR(key.y, std::sin(glm::radians(40.0f)), 1e-5f);
    EXPECT_GT(glm::dot(fill, a.right), 0.5f);
    // The rim comes from beyond the subject.
    EXPECT_LT(glm::dot(rim, back), -0.3f);
    EXPECT_GT(rim.y, 0.3f);
    EXPECT_FLOAT_EQ(f.extra_lights[0].radiance_linear.x,
                    kStudioFillRatio * 4.0f * f.sun.color_linear.x);
    EXPECT_FLOAT_EQ(f.extra_lights[1].radiance_linear.y,
                    kStudioRimRatio * 4.0f * f.sun.color_linear.y);
  }
}

TEST(StudioLights, OnlyTheStudioHasThem) {
  anim::Track track;
  anim::Pose pose;
  pose.body_position_m = {0, -1, 2};
  FrameSettings s;
  for (const EnvironmentStyle style :
       {EnvironmentStyle::studio, EnvironmentStyle::meadow, EnvironmentStyle::checker}) {
    s.environment.style = style;
    const FrameDrawList f =
        build_frame(testing::toy_model(), testing::kBinding, track, pose, pose, s);
    const bool studio = style == EnvironmentStyle::studio;
    EXPECT_EQ(f.extra_lights[1].radiance_linear.x > 0.0f, studio);
    EXPECT_EQ(f.sun.direction_to_sun == s.sun.direction_to_sun, !studio);
  }
}

}  // namespace
}  // namespace papilio::scene
