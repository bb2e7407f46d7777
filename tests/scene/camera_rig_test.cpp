// Cameras: which way they look and where they sit.
#include "scene/camera_rig.h"

#include <cmath>

#include <gtest/gtest.h>

#include "toy_model.h"

namespace papilio::scene {
namespace {

using testing::apply;
using testing::kBinding;
using testing::toy_model;

TEST(CameraRig, SideCameraStandsToTheRightAboveAndAheadSoTheFlightRunsLeftToRight) {
  anim::Pose pose;
  pose.beat_mean_position_m = {0, -1, 10};
  CameraSettings s;
  s.mode = CameraMode::side;
  const CameraView v = camera_view(s, pose, 0.1, 16.0 / 9.0);
  // To the flight's right, a little above and ahead, at the side distance.
  EXPECT_LT(v.position_m.x, -0.5 * s.side_distance_m);
  EXPECT_GT(v.position_m.y, -1.0 + 0.2 * s.side_distance_m);
  EXPECT_GT(v.position_m.z, 10.0 + 0.1 * s.side_distance_m);
  EXPECT_NEAR(glm::length(glm::dvec3(v.position_m) - glm::dvec3(0, -1, 10)), s.side_distance_m,
              1e-5);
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

}  // namespace
}  // namespace papilio::scene
