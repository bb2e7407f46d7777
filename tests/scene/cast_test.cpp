// The butterflies a clip shows (scene/cast.h).
#include "scene/cast.h"

#include <gtest/gtest.h>

#include "toy_model.h"

namespace papilio::scene {
namespace {

using testing::apply;
using testing::kBinding;
using testing::toy_model;

anim::Track straight_track(glm::dvec3 start, double speed_m_s, int frames) {
  anim::Track t;
  t.fps = 10;
  for (int i = 0; i < frames; ++i) {
    anim::Pose p;
    p.t_s = i / 10.0;
    p.body_position_m = start + glm::dvec3(0, 0, speed_m_s * p.t_s);
    p.beat_mean_position_m = p.body_position_m;
    p.beat_mean_velocity_m_s = {0, 0, speed_m_s};
    p.wing_theta_rad = 0.1 * i;
    t.poses.push_back(p);
  }
  return t;
}

TEST(Cast, OneButterflyDrawsAsBuildFrameDoes) {
  const anim::Track track = straight_track({0, 0, 0}, 1.0, 5);
  const Cast cast = single_cast(track);
  const FrameSettings s;
  const FrameDrawList a = build_cast_frame(toy_model(), kBinding, cast, 3, -1, s);
  const FrameDrawList b =
      build_frame(toy_model(), kBinding, track, track.poses[3], track.poses[3], s);
  ASSERT_EQ(a.items.size(), b.items.size());
  for (std::size_t i = 0; i < a.items.size(); ++i) {
    EXPECT_EQ(a.items[i].model_to_world, b.items[i].model_to_world);
    EXPECT_EQ(a.items[i].tint, glm::vec3(1.0f));
  }
  EXPECT_EQ(a.camera.view, b.camera.view);
  EXPECT_FALSE(a.far_stand_ins);
}

TEST(Cast, AFlockIsEveryMemberSizedAndTintedWithTheCameraOnTheirMean) {
  std::vector<CastMember> members;
  members.push_back(
      {"flock_0000", straight_track({-1, 0, 0}, 1.0, 5), 1.0, glm::vec3(1.0f), std::nullopt});
  members.push_back(
      {"flock_0001", straight_track({1, 0.5, 0}, 3.0, 5), 2.0, glm::vec3(0.8f), std::nullopt});
  const Cast cast = flock_cast(members);
  // The mean: x 0, y 0.25, z the mean of 1 and 3 m/s times t.
  const anim::Pose& mean = cast.camera().poses[4];
  EXPECT_DOUBLE_EQ(mean.body_position_m.x, 0.0);
  EXPECT_DOUBLE_EQ(mean.body_position_m.y, 0.25);
  EXPECT_DOUBLE_EQ(mean.body_position_m.z, 2.0 * 0.4);
  EXPECT_DOUBLE_EQ(mean.beat_mean_velocity_m_s.z, 2.0);
  const FrameDrawList f = build_cast_frame(toy_model(), kBinding, cast, 4, -1, FrameSettings{});
  const std::size_t per = toy_model().meshes.size();
  ASSERT_EQ(f.items.size(), 2 * per);
  EXPECT_TRUE(f.far_stand_ins);
  for (std::size_t i = 0; i < f.items.size(); ++i) {
    const int m = static_cast<int>(i / per);
    EXPECT_EQ(f.items[i].butterfly, m);
    EXPECT_EQ(f.items[i].tint, members[static_cast<std::size_t>(m)].tint);
  }
  // Member 1 is twice the size about its body: a point 1 cm from the body
  // origin lands 2 cm from the body.
  const std::vector<glm::mat4> one =
      butterfly_node_transforms(toy_model(), kBinding, cast.members[1].track.poses[4], 1.0);
  const std::vector<glm::mat4> two =
      butterfly_node_transforms(toy_model(), kBinding, cast.members[1].track.poses[4], 2.0);
  const glm::vec3 body(cast.members[1].track.poses[4].body_position_m);
  const glm::vec3 p1 = apply(one[static_cast<std::size_t>(kBinding.left_wing)], {0.01f, 0, 0});
  const glm::vec3 p2 = apply(two[static_cast<std::size_t>(kBinding.left_wing)], {0.01f, 0, 0});
  EXPECT_NEAR(glm::length(p2 - body), 2.0f * glm::length(p1 - body), 1e-5f);
  // Tracks over other frames cannot make one cast.
  members[1].track.poses.pop_back();
  EXPECT_THROW(flock_cast(members), std::invalid_argument);
}

TEST(Cast, FlockTintsAreSeededAndWithinTheirVariation) {
  EXPECT_EQ(flock_tint(7, 3, 0.2), flock_tint(7, 3, 0.2));
  EXPECT_NE(flock_tint(7, 3, 0.2), flock_tint(7, 4, 0.2));
  EXPECT_NE(flock_tint(7, 3, 0.2), flock_tint(8, 3, 0.2));
  EXPECT_EQ(flock_tint(7, 3, 0.0), glm::vec3(1.0f));
  for (std::size_t k = 0; k < 200; ++k) {
    const glm::vec3 t = flock_tint(1, k, 0.2);
    EXPECT_GE(t.g, 0.8f);  // green is the brightness alone
    EXPECT_LE(t.g, 1.2f);
    EXPECT_NEAR(t.r + t.b, 2 * t.g, 1e-5f);  // the warm-cool shift is balanced
    EXPECT_LE(std::abs(t.r - t.g), 0.1f * t.g + 1e-6f);
  }
}

}  // namespace
}  // namespace papilio::scene
