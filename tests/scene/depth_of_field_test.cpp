// The thin-lens views: every one projects the focus plane where the centre
// view does; nearer and farther points spread over the aperture.
#include "scene/depth_of_field.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace papilio::scene {
namespace {

glm::dvec2 project(const CameraView& v, const glm::dvec3& p) {
  const glm::dvec4 c = glm::dmat4(v.projection) * glm::dmat4(v.view) * glm::dvec4(p, 1.0);
  return {c.x / c.w, c.y / c.w};
}

TEST(DepthOfField, TheFocusPlaneStaysAndTheBackgroundSpreads) {
  CameraView centre;
  centre.view = glm::lookAt(glm::vec3(0.1f, 0.2f, -1.0f), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
  centre.projection = glm::perspective(0.6f, 16.0f / 9.0f, 0.01f, 100.0f);
  const glm::dvec3 focus(0, 0, 0);
  const std::vector<CameraView> views = aperture_views(centre, focus, 0.01, 16);
  ASSERT_EQ(views.size(), 16u);
  // A point beside the focus point, on the focus plane (the same view depth).
  const glm::dvec3 on_plane =
      focus + glm::dvec3(glm::inverse(glm::dmat3(centre.view)) * glm::dvec3(0.05, -0.03, 0.0));
  const glm::dvec3 behind(0.3, -0.5, 3.0);
  double spread = 0;
  for (const CameraView& v : views) {
    EXPECT_NEAR(glm::length(project(v, focus) - project(centre, focus)), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(project(v, on_plane) - project(centre, on_plane)), 0.0, 1e-6);
    spread = std::max(spread, glm::length(project(v, behind) - project(centre, behind)));
    // The eye moved within the aperture.
    EXPECT_LE(glm::length(glm::dvec3(v.position_m) - glm::dvec3(0.1, 0.2, -1.0)), 0.01 + 1e-6);
  }
  EXPECT_GT(spread, 1e-3);
}

TEST(DepthOfField, ApertureFromFocalLengthAndFNumber) {
  // 35° vertical on a 24 mm sensor: a 38 mm lens; at f/2 a 9.5 mm radius.
  const double r = aperture_radius_m({2.0, 24.0}, 35.0 * 3.141592653589793 / 180);
  EXPECT_NEAR(r, 0.012 / std::tan(17.5 * 3.141592653589793 / 180) / 4, 1e-12);
  EXPECT_NEAR(r, 0.0095, 0.0001);
  EXPECT_EQ(aperture_radius_m({0.0, 24.0}, 0.6), 0.0);  // a pinhole
}

}  // namespace
}  // namespace papilio::scene
