// The exported node transforms reproduce the renderer's placement:
// glTF-style locals (body relative to its parent's rest pose, wings rest
// local then ±θ) compose to scene::node_world_transforms, also for a model
// whose body sits under a moved, turned parent.
#include "io/export/animation_export.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/pose_transforms.h"

namespace papilio::io {
namespace {

scene::Model nested_model() {
  scene::Model m;
  m.nodes.push_back({"root",
                     -1,
                     glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(0.3, -0.2, 1.0)) *
                               glm::rotate(glm::dmat4(1.0), 0.4, glm::dvec3(0, 1, 0))),
                     {}});
  m.nodes.push_back(
      {"body", 0, glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(0.01, 0.02, -0.03))), {}});
  m.nodes.push_back({"wing_left",
                     1,
                     glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(0.002, 0.001, 0.0012)) *
                               glm::rotate(glm::dmat4(1.0), 0.1, glm::dvec3(0, 0, 1))),
                     {}});
  m.nodes.push_back({"wing_right",
                     1,
                     glm::mat4(glm::translate(glm::dmat4(1.0), glm::dvec3(-0.002, 0.001, 0.0012))),
                     {}});
  return m;
}

double max_diff(const glm::dmat4& a, const glm::dmat4& b) {
  double d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

TEST(AnimationExport, LocalsComposeToTheRendererPlacement) {
  const scene::Model m = nested_model();
  const scene::ModelBinding b{1, 2, 3};
  for (const double phi : {0.0, 0.2229, -0.1}) {
    anim::Pose pose;
    pose.body_position_m = {0.0, -1.25, 3.5};
    pose.body_pitch_rad = phi;
    pose.wing_theta_rad = 0.7;
    const auto renderer = scene::node_world_transforms(m, b, pose);
    const glm::dmat4 body = scene::rest_world_transform(m, 0) * body_local_transform(m, b, pose);
    EXPECT_LT(max_diff(body, glm::dmat4(renderer[1])), 1e-6);
    EXPECT_LT(max_diff(body, body_world_transform(m, b, pose)), 1e-12);
    EXPECT_LT(
        max_diff(body * wing_local_transform(m, 2, pose.wing_theta_rad), glm::dmat4(renderer[2])),
        1e-6);
    EXPECT_LT(
        max_diff(body * wing_local_transform(m, 3, -pose.wing_theta_rad), glm::dmat4(renderer[3])),
        1e-6);
    // The body origin lands on the Track's position.
    EXPECT_LT(glm::length(glm::dvec3(body[3]) - pose.body_position_m), 1e-12);
  }
}

TEST(AnimationExport, DecomposeRebuildsRigidTransforms) {
  const glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(1, 2, 3)) *
                       glm::rotate(glm::dmat4(1.0), 2.5, glm::normalize(glm::dvec3(1, -2, 0.5)));
  const Trs t = decompose(m);
  const glm::dmat4 back =
      glm::translate(glm::dmat4(1.0), t.translation) * glm::mat4_cast(t.rotation);
  EXPECT_LT(max_diff(back, m), 1e-12);
  EXPECT_NEAR(t.scale.x, 1, 1e-12);
}

TEST(AnimationExport, KeyTimeIsFrameOverFps) {
  EXPECT_DOUBLE_EQ(key_time_s(0, 60), 0.0);
  EXPECT_DOUBLE_EQ(key_time_s(120, 60), 2.0);
  EXPECT_DOUBLE_EQ(key_time_s(45, 30), 1.5);
}

}  // namespace
}  // namespace papilio::io
