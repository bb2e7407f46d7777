// frame_bounds on plain boxes, no GL: the boxes follow from the projection by hand.
#include "render/frame_bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace papilio::render::detail {
namespace {

constexpr int kWidth = 100, kHeight = 100, kMap = 1000;

// Clip space = world space (w = 1): window x = (x / 2 + 1/2) * width. Shadow uv =
// (0.1 x + 0.5, 0.1 z + 0.5): one world metre is 100 texels.
FrameConstants constants(bool shadows) {
  FrameConstants c;
  c.world_to_clip = glm::mat4(1.0f);
  c.world_to_shadow_uv = glm::mat4(0.0f);
  c.world_to_shadow_uv[0][0] = 0.1f;  // du/dx
  c.world_to_shadow_uv[2][1] = 0.1f;  // dv/dz
  c.world_to_shadow_uv[3][0] = 0.5f;
  c.world_to_shadow_uv[3][1] = 0.5f;
  c.world_to_shadow_uv[3][3] = 1.0f;
  c.shadows = shadows;
  return c;
}

scene::FrameDrawList frame_on_ground(float ground_height_m) {
  scene::FrameDrawList f;
  f.environment.ground_height_m = ground_height_m;
  return f;
}

PlacedBox unit_box(const glm::mat4& model_to_world = glm::mat4(1.0f)) {
  return {glm::vec3(-0.5f), glm::vec3(0.5f), model_to_world};
}

void expect_box(const PixelBox& b, int x0, int y0, int x1, int y1) {
  EXPECT_EQ(b.x0, x0);
  EXPECT_EQ(b.y0, y0);
  EXPECT_EQ(b.x1, x1);
  EXPECT_EQ(b.y1, y1);
}

TEST(FrameBounds, LayerIsTheProjectedBoxPlusTheMargin) {
  const std::vector<PlacedBox> boxes{unit_box()};
  const FrameBounds b =
      frame_bounds(boxes, frame_on_ground(0), constants(false), kWidth, kHeight, kMap);
  expect_box(b.layer, 25 - 2, 25 - 2, 75 + 2,
             75 + 2);  // x, y in [-0.5, 0.5] -> pixels 25..75, 2 px margin
  EXPECT_FALSE(b.shadow);
}

TEST(FrameBounds, NothingDrawnIsAnEmptyLayerAndNoShadow) {
  const FrameBounds b =
      frame_bounds({}, frame_on_ground(0), constants(true), kWidth, kHeight, kMap);
  EXPECT_TRUE(b.layer.empty());
  EXPECT_FALSE(b.shadow);
}

TEST(FrameBounds, ABoxBehindTheCameraCoversNothing) {
  const std::vector<PlacedBox> boxes{
      unit_box(glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -5)))};
  EXPECT_TRUE(frame_bounds(boxes, frame_on_ground(0), constants(false), kWidth, kHeight, kMap)
                  .layer.empty());
}

TEST(FrameBounds, NonFiniteInputIsTheWholeTarget) {
  glm::mat4 broken(1.0f);
  broken[3][0] = std::numeric_limits<float>::quiet_NaN();
  const std::vector<PlacedBox> boxes{unit_box(broken)};
  const FrameBounds b =
      frame_bounds(boxes, frame_on_ground(0), constants(true), kWidth, kHeight, kMap);
  expect_box(b.layer, 0, 0, kWidth, kHeight);
  ASSERT_TRUE(b.shadow);
  expect_box(b.shadow_clear, 0, 0, kMap, kMap);
}

TEST(FrameBounds, ShadowRegionIsTheFootprintGrownForPcf) {
  const std::vector<PlacedBox> boxes{unit_box()};
  const FrameBounds b =
      frame_bounds(boxes, frame_on_ground(0), constants(true), kWidth, kHeight, kMap);
  ASSERT_TRUE(b.shadow);
  // x, z in [-0.5, 0.5] -> texels 450..550; region +3 texels, clear +3 more.
  expect_box(b.shadow_clear, 444, 444, 556, 556);
  EXPECT_FLOAT_EQ(b.shadow_region_uv.x, 0.447f);
  EXPECT_FLOAT_EQ(b.shadow_region_uv.w, 0.553f);
  // That ground (y = 0, x and z in [-0.53, 0.53]) on screen: x 23.5..76.5, y = 50; 2 px margin.
  expect_box(b.shadow_screen, 21, 48, 79, 52);
}

TEST(FrameBounds, ACasterOutsideTheMapCastsNoShadow) {
  const std::vector<PlacedBox> boxes{
      unit_box(glm::translate(glm::mat4(1.0f), glm::vec3(1000, 0, 0)))};
  EXPECT_FALSE(
      frame_bounds(boxes, frame_on_ground(0), constants(true), kWidth, kHeight, kMap).shadow);
}

TEST(FrameBounds, TheTrailWidensTheLayer) {
  scene::FrameDrawList f = frame_on_ground(0);
  f.trail.points_m = {{-0.5f, 0.0f, 0.0f}, {0.5f, 0.0f, 0.0f}};
  f.trail.width_px = 4.0f;
  const FrameBounds b = frame_bounds({}, f, constants(false), kWidth, kHeight, kMap);
  expect_box(b.layer, 25 - 2 - 4, 50 - 2 - 4, 75 + 2 + 4, 50 + 2 + 4);
}

}  // namespace
}  // namespace papilio::render::detail
