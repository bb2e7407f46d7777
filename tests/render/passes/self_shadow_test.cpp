// The sun's view fitted to the model (self_shadow.h): it holds every mesh,
// its texels do not change size while the wings flap, and it refuses nothing
// it cannot bound.
#include "render/passes/self_shadow.h"

#include <cmath>
#include <limits>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace papilio::render::detail {
namespace {

// A body box and two wing boxes hinged at the body, flapped by `flap_rad`.
std::vector<PlacedBox> butterfly_boxes(float flap_rad, glm::vec3 at_m) {
  const glm::mat4 place = glm::translate(glm::mat4(1.0f), at_m);
  const PlacedBox body{{-0.004f, -0.004f, -0.02f}, {0.004f, 0.004f, 0.02f}, place};
  const PlacedBox wing{{0.0f, -0.001f, -0.03f}, {0.05f, 0.001f, 0.03f}, place};
  PlacedBox left = wing, right = wing;
  left.model_to_world = place * glm::rotate(glm::mat4(1.0f), flap_rad, glm::vec3(0, 0, 1));
  right.model_to_world = place * glm::rotate(glm::mat4(1.0f), -flap_rad, glm::vec3(0, 0, 1)) *
                         glm::scale(glm::mat4(1.0f), glm::vec3(-1, 1, 1));
  return {body, left, right};
}

TEST(SelfShadow, HoldsEveryCornerOfEveryMeshInsideTheMap) {
  const glm::vec3 sun = glm::normalize(glm::vec3(0.35f, 0.55f, -1.0f));
  for (const float flap : {-1.0f, 0.0f, 0.7f, 1.3f}) {
    const auto boxes = butterfly_boxes(flap, {3.0f, -1.2f, 40.0f});
    const auto view = fit_self_shadow(boxes, sun, 512);
    ASSERT_TRUE(view.has_value());
    for (const PlacedBox& box : boxes)
      for (const glm::vec4& corner : box_corners(box)) {
        const glm::vec4 uv = view->world_to_uv * (box.model_to_world * corner);
        // One texel of margin on each side for the PCF taps.
        const float texel = 1.0f / 512.0f;
        EXPECT_GT(uv.x, texel);
        EXPECT_LT(uv.x, 1.0f - texel);
        EXPECT_GT(uv.y, texel);
        EXPECT_LT(uv.y, 1.0f - texel);
        EXPECT_GT(uv.z, 0.0f);
        EXPECT_LT(uv.z, 1.0f);
      }
    // A 10 cm model gets texels under half a millimetre.
    EXPECT_LT(view->texel_m, 0.5e-3f);
  }
}

TEST(SelfShadow, TexelsKeepTheirSizeThroughMostOfAFlap) {
  const glm::vec3 sun = glm::normalize(glm::vec3(0.35f, 0.55f, -1.0f));
  int changes = 0;
  float previous = 0.0f;
  for (int i = 0; i <= 100; ++i) {
    const float flap = -0.6f + 1.2f * static_cast<float>(i) / 100.0f;
    const auto view = fit_self_shadow(butterfly_boxes(flap, {0, 0, 0}), sun, 512);
    ASSERT_TRUE(view.has_value());
    if (i > 0 && view->texel_m != previous) ++changes;
    previous = view->texel_m;
  }
  // The bounds change every step; the radius only at its 2^(1/4) steps.
  EXPECT_LE(changes, 2);
}

TEST(SelfShadow, NothingToFitGivesNoView) {
  const glm::vec3 sun(0.0f, 1.0f, 0.0f);
  EXPECT_FALSE(fit_self_shadow({}, sun, 512).has_value());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<PlacedBox> bad{{{0, 0, 0}, {nan, 1, 1}, glm::mat4(1.0f)}};
  EXPECT_FALSE(fit_self_shadow(bad, sun, 512).has_value());
  const std::vector<PlacedBox> point{{{1, 1, 1}, {1, 1, 1}, glm::mat4(1.0f)}};
  EXPECT_FALSE(fit_self_shadow(point, sun, 512).has_value());
}

}  // namespace
}  // namespace papilio::render::detail
