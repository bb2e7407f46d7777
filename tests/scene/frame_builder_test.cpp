// The draw list of one frame.
#include "scene/frame_builder.h"

#include <cmath>

#include <gtest/gtest.h>

#include "toy_model.h"

namespace papilio::scene {
namespace {

using testing::apply;
using testing::kBinding;
using testing::toy_model;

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

}  // namespace
}  // namespace papilio::scene
