// Node transforms for a pose: body motion, pitch sign, wing flap signs.
#include "scene/pose_transforms.h"

#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "toy_model.h"

namespace papilio::scene {
namespace {

using testing::apply;
using testing::kBinding;
using testing::toy_model;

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

TEST(PoseTransforms, OneNodesRestTransformEqualsTheWholeHierarchysToTheBit) {
  Model m = toy_model();
  m.nodes[0].local_transform = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0, 1, 0));
  m.nodes[1].local_transform = glm::translate(glm::mat4(1.0f), {0.1f, 0.2f, 0.3f});
  const std::vector<glm::mat4> all = rest_world_transforms(m);
  for (int node = 0; node < 4; ++node) {
    EXPECT_EQ(glm::mat4(rest_world_transform(m, node)), all[static_cast<std::size_t>(node)])
        << node;
  }
  EXPECT_EQ(rest_world_transform(m, -1), glm::dmat4(1.0));
}

}  // namespace
}  // namespace papilio::scene
