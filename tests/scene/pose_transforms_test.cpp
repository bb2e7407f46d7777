// Node transforms for a pose: body motion, pitch sign, wing flap signs.
#include "scene/pose_transforms.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "scene/camera_rig.h"
#include "scene/frame_builder.h"
#include "scene/image_average.h"

namespace papilio::scene {
namespace {

// root -> body -> wing_left (hinge at x = +0.004), wing_right (x = -0.004).
Model toy_model() {
  Model m;
  m.nodes.push_back({"root", -1, glm::mat4(1.0f), {}});
  m.nodes.push_back({"body", 0, glm::mat4(1.0f), {0}});
  m.nodes.push_back({"wing_left", 1, glm::translate(glm::mat4(1.0f), {0.004f, 0, 0}), {1}});
  m.nodes.push_back({"wing_right", 1, glm::translate(glm::mat4(1.0f), {-0.004f, 0, 0}), {2}});
  m.meshes.resize(3);
  return m;
}
const ModelBinding kBinding{1, 2, 3};

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

TEST(PoseTransforms, BodyOriginGoesToThePosePosition) {
  anim::Pose pose;
  pose.body_position_m = {0.0, -1.5, 12.0};
  const auto world = node_world_transforms(toy_model(), kBinding, pose);
  const glm::vec3 origin = apply(world[1], {0, 0, 0});
  EXPECT_NEAR(origin.y, -1.5f, 1e-6);
  EXPECT_NEAR(origin.z, 12.0f, 1e-6);
}

TEST(PoseTransforms, PositivePitchRaisesTheNose) {
  anim::Pose pose;
  pose.body_pitch_rad = 0.3;
  const auto world = node_world_transforms(toy_model(), kBinding, pose);
  const glm::vec3 nose = apply(world[1], {0, 0, 0.02f});
  EXPECT_NEAR(nose.y, 0.02f * std::sin(0.3f), 1e-6);
  EXPECT_NEAR(nose.z, 0.02f * std::cos(0.3f), 1e-6);
}

TEST(PoseTransforms, PositiveThetaRaisesBothWingTips) {
  anim::Pose pose;
  pose.wing_theta_rad = 0.5;
  const auto world = node_world_transforms(toy_model(), kBinding, pose);
  const glm::vec3 left_tip = apply(world[2], {0.055f, 0, 0});
  const glm::vec3 right_tip = apply(world[3], {-0.055f, 0, 0});
  EXPECT_NEAR(left_tip.y, 0.055f * std::sin(0.5f), 1e-6);
  EXPECT_NEAR(right_tip.y, 0.055f * std::sin(0.5f), 1e-6);
  EXPECT_NEAR(left_tip.x, 0.004f + 0.055f * std::cos(0.5f), 1e-6);  // pivots at the hinge
  EXPECT_NEAR(right_tip.x, -left_tip.x, 1e-6);
}

TEST(CameraRig, SideCameraLooksAlongPlusXSoTheFlightRunsLeftToRight) {
  anim::Pose pose;
  pose.beat_mean_position_m = {0, -1, 10};
  CameraSettings s;
  s.mode = CameraMode::side;
  const CameraView v = camera_view(s, pose, 0.1, 16.0 / 9.0);
  EXPECT_NEAR(v.position_m.x, -s.side_distance_m, 1e-6);
  const glm::vec4 ahead = v.projection * v.view * glm::vec4(0, -1, 10.1f, 1);
  EXPECT_GT(ahead.x / ahead.w, 0.0);  // forward (+z) is to the right
  const glm::vec4 centre = v.projection * v.view * glm::vec4(0, -1, 10, 1);
  EXPECT_NEAR(centre.x / centre.w, 0.0, 1e-5);
  EXPECT_NEAR(centre.y / centre.w, 0.0, 1e-5);
}

TEST(CameraRig, FollowCameraIsBehindAndAimsAtTheLaggedBody) {
  anim::Pose pose;
  pose.body_position_m = {0, 0, 10};
  pose.beat_mean_position_m = {0, 0, 9.83};
  pose.beat_mean_velocity_m_s = {0, 0, 3.4};
  CameraSettings s;
  s.follow_lag_s = 0.02;
  const glm::dvec3 target = tracked_point_m(pose, s.follow_lag_s, 0.1);
  EXPECT_NEAR(target.z, 9.83 + 3.4 * (0.05 - 0.02), 1e-12);
  const CameraView v = camera_view(s, pose, 0.1, 16.0 / 9.0);
  EXPECT_LT(v.position_m.z, target.z);  // behind
  EXPECT_GT(v.position_m.y, target.y);  // above
}

TEST(FrameBuilder, TrailEndsAtTheBodyAndDrawsEveryMesh) {
  anim::Track track;
  track.path_interval_s = 0.5;
  track.path_m = {{0, 0, 0}, {0, -0.5, 1}, {0, -0.8, 2}};
  anim::Pose pose;
  pose.t_s = 0.75;
  pose.body_position_m = {0, -0.6, 1.4};
  FrameSettings s;
  s.trail = true;
  const FrameDrawList f = build_frame(toy_model(), kBinding, track, pose, pose, s);
  EXPECT_EQ(f.items.size(), 3u);
  ASSERT_EQ(f.trail.points_m.size(), 3u);  // two path points up to t, then the body
  EXPECT_FLOAT_EQ(f.trail.points_m.back().z, 1.4f);
}

TEST(ImageAverage, AveragesInLinearLightWithPremultipliedAlpha) {
  Image black{1, 1, {0, 0, 0, 255}}, white{1, 1, {255, 255, 255, 255}}, clear{1, 1, {0, 0, 0, 0}};
  const Image grey = average_images({black, white});
  EXPECT_EQ(grey.rgba[0], 188);  // linear 0.5 is sRGB 188, not 128
  const Image half = average_images({white, clear});
  EXPECT_EQ(half.rgba[0], 255);  // straight alpha keeps the colour
  EXPECT_EQ(half.rgba[3], 128);
}

}  // namespace
}  // namespace papilio::scene
