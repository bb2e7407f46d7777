// Cameras: which way they look and where they sit.
#include "scene/camera_rig.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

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

// Frames 10..14, the butterfly hovering at x = 0, 1, ..., 4: a fixed camera
// at (2, 5, 0) is straight above frame 12's.
anim::Track hovering_track() {
  anim::Track t;
  t.first_frame = 10;
  for (int i = 0; i < 5; ++i) {
    anim::Pose p;
    p.t_s = i / 60.0;
    p.body_position_m = p.beat_mean_position_m = {static_cast<double>(i), 0, 0};
    t.poses.push_back(p);
  }
  return t;
}

std::string unaimable_message(const anim::Track& track, std::vector<std::int64_t> frames,
                              std::vector<int> neighbours) {
  CameraSettings s;
  s.mode = CameraMode::fixed;
  s.fixed_position_m = {2, 5, 0};
  try {
    check_camera_views(s, track, 0.1, frames, neighbours);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(CameraRig, OnlyTheRenderedFramesAndTheirMotionNeighboursMustBeAimable) {
  const anim::Track track = hovering_track();
  EXPECT_EQ(unaimable_message(track, {10, 14}, {}), "");  // a sparse list skips frame 12
  EXPECT_EQ(unaimable_message(track, {10, 11, 13, 14}, {}), "");
  const std::string own = unaimable_message(track, {11, 12}, {});
  EXPECT_NE(own.find("at frame 12 (t = "), std::string::npos) << own;
  EXPECT_NE(own.find("move it (camera.fixed_position_m)"), std::string::npos) << own;
  // Frame 13's vector pass looks back at 12, frame 11's motion pass ahead at it.
  const std::string back = unaimable_message(track, {13}, {-1});
  EXPECT_NE(back.find("at frame 12 (t = 0.033333 s), which frame 13's motion passes look at, "
                      "the fixed"),
            std::string::npos)
      << back;
  EXPECT_NE(unaimable_message(track, {11}, {1}).find("frame 11's motion passes"),
            std::string::npos);
  EXPECT_EQ(unaimable_message(track, {13, 14}, {1}), "");
  // Frame 12 rendered and frame 11's neighbour: named as itself.
  const std::string both = unaimable_message(track, {11, 12, 13}, {1});
  EXPECT_NE(both.find("at frame 12 (t = 0.033333 s) the fixed"), std::string::npos) << both;
  // A neighbour past the track's end is not looked at.
  EXPECT_EQ(unaimable_message(track, {14}, {1}), "");
}

}  // namespace
}  // namespace papilio::scene
