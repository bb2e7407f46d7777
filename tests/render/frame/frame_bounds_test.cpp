// frame_bounds on plain boxes, no GL: the boxes follow from the projection by hand.
#include "render/frame/frame_bounds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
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
  c.ground = true;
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

// A perspective camera's constants: clip_to_world as the renderer sets it.
FrameConstants camera_constants(glm::vec3 eye_m, glm::vec3 target_m, glm::vec3 up, float fov_rad,
                                float near_m, float far_m) {
  FrameConstants c = constants(false);
  c.world_to_clip = glm::perspective(fov_rad, static_cast<float>(kWidth) / kHeight, near_m, far_m) *
                    glm::lookAt(eye_m, target_m, up);
  c.clip_to_world = glm::inverse(c.world_to_clip);
  return c;
}

// environment.glsl's ground_hit at a pixel's centre: its segment from the
// near to the far plane meets y = g.
bool pixel_sees_ground(const FrameConstants& c, int x, int y, float g) {
  const float nx = (static_cast<float>(x) + 0.5f) / kWidth * 2.0f - 1.0f;
  const float ny = (static_cast<float>(y) + 0.5f) / kHeight * 2.0f - 1.0f;
  const glm::vec4 near_h = c.clip_to_world * glm::vec4(nx, ny, -1.0f, 1.0f);
  const glm::vec4 far_h = c.clip_to_world * glm::vec4(nx, ny, 1.0f, 1.0f);
  const glm::vec3 near_m = glm::vec3(near_h) / near_h.w;
  const glm::vec3 dir = glm::vec3(far_h) / far_h.w - near_m;
  const float s = (g - near_m.y) / dir.y;
  return s >= 0.0f && s <= 1.0f;
}

TEST(FrameBounds, TheGroundBoxHoldsEveryPixelThatSeesTheGroundAndLittleMore) {
  struct View {
    glm::vec3 eye, target, up;
    float far_m;
  };
  const float g = -0.3f;
  const std::vector<View> views{
      {{0, 1.5f, 4}, {0, 0.5f, 0}, {0, 1, 0}, 200},  // the follow camera's kind
      {{0, 0.2f, 4}, {0, 0.6f, 0}, {0, 1, 0}, 200},  // looking up: a thin band
      {{1, 2, 3}, {0, 0, 0}, glm::normalize(glm::vec3(0.4f, 1, 0)), 200},  // rolled
      {{0, 3, 0}, {2, 2.6f, -5}, {0, 1, 0}, 8},    // the far plane cuts the ground
      {{0, 5, 0.01f}, {0, 0, 0}, {0, 1, 0}, 200},  // straight down: all ground
  };
  for (std::size_t v = 0; v < views.size(); ++v) {
    SCOPED_TRACE("view " + std::to_string(v));
    const FrameConstants c =
        camera_constants(views[v].eye, views[v].target, views[v].up, 0.9f, 0.05f, views[v].far_m);
    scene::FrameDrawList f = frame_on_ground(g);
    const PixelBox box = frame_bounds({}, f, c, kWidth, kHeight, kMap).ground;
    PixelBox hits{kWidth, kHeight, 0, 0};
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) {
        if (!pixel_sees_ground(c, x, y, g)) continue;
        EXPECT_TRUE(x >= box.x0 && x < box.x1 && y >= box.y0 && y < box.y1)
            << "pixel " << x << ", " << y << " sees the ground outside the box";
        hits = {std::min(hits.x0, x), std::min(hits.y0, y), std::max(hits.x1, x + 1),
                std::max(hits.y1, y + 1)};
      }
    }
    ASSERT_FALSE(hits.empty());
    // Tight: the 2 px margin and a pixel of rounding each side, clamped to the target.
    EXPECT_GE(box.x0, hits.x0 - 3);
    EXPECT_GE(box.y0, hits.y0 - 3);
    EXPECT_LE(box.x1, hits.x1 + 3);
    EXPECT_LE(box.y1, hits.y1 + 3);
  }
}

TEST(FrameBounds, ACameraLookingUpSeesNoGroundAndOneLookingDownSeesOnlyGround) {
  const FrameConstants up = camera_constants({0, 1, 0}, {0, 10, -1}, {0, 0, -1}, 0.9f, 0.05f, 200);
  EXPECT_TRUE(frame_bounds({}, frame_on_ground(0), up, kWidth, kHeight, kMap).ground.empty());
  const FrameConstants down =
      camera_constants({0, 1, 0}, {0, -10, -1}, {0, 0, -1}, 0.9f, 0.05f, 200);
  expect_box(frame_bounds({}, frame_on_ground(0), down, kWidth, kHeight, kMap).ground, 0, 0, kWidth,
             kHeight);
}

TEST(FrameBounds, AGroundBoxOfNonFiniteInputIsTheWholeTarget) {
  FrameConstants c = constants(false);
  c.clip_to_world[1][1] = std::numeric_limits<float>::infinity();
  expect_box(frame_bounds({}, frame_on_ground(0), c, kWidth, kHeight, kMap).ground, 0, 0, kWidth,
             kHeight);
}

// Every pixel of `outer` lies in exactly one of box_minus's boxes or in `inner`.
void expect_partition(const PixelBox& outer, const PixelBox& inner) {
  const std::vector<PixelBox> rest = box_minus(outer, inner);
  EXPECT_LE(rest.size(), 4u);
  for (int y = -2; y < kHeight + 2; ++y) {
    for (int x = -2; x < kWidth + 2; ++x) {
      const auto in = [x, y](const PixelBox& b) {
        return x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
      };
      int count = in(inner) && in(outer) ? 1 : 0;
      for (const PixelBox& b : rest) {
        EXPECT_FALSE(b.empty());
        count += in(b) ? 1 : 0;
      }
      ASSERT_EQ(count, in(outer) ? 1 : 0) << "pixel " << x << ", " << y;
    }
  }
}

TEST(FrameBounds, ABoxLessAnotherIsTheRestOfItOnce) {
  const PixelBox outer{10, 20, 90, 70};
  expect_partition(outer, {30, 30, 60, 50});    // inside: four boxes
  expect_partition(outer, {0, 0, 100, 40});     // across the bottom
  expect_partition(outer, {50, 10, 120, 100});  // the right part
  expect_partition(outer, {0, 0, 5, 5});        // apart: the whole outer
  expect_partition(outer, {0, 0, 100, 100});    // covering: nothing left
  expect_partition(outer, {});
  EXPECT_EQ(box_minus(outer, {30, 30, 60, 50}).size(), 4u);
  EXPECT_TRUE(box_minus(outer, {0, 0, 100, 100}).empty());
  expect_box(box_intersection(outer, {50, 10, 120, 100}), 50, 20, 90, 70);
}

TEST(FrameBounds, ABoxMayShowUnlessWhollyBeyondOnePlaneOfTheGrownView) {
  // Identity clip: the view is x, y, z in [-1, 1]; 1 px = 0.02 in x.
  const glm::mat4 clip(1.0f);
  const auto at = [](float x, float y, float z) {
    return PlacedBox{glm::vec3(-0.1f), glm::vec3(0.1f),
                     glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z))};
  };
  EXPECT_TRUE(box_may_show(at(0, 0, 0), clip, kWidth, kHeight, 4.0f));
  EXPECT_TRUE(box_may_show(at(1.05f, 0, 0), clip, kWidth, kHeight, 4.0f));  // straddles the edge
  // Its near side 0.08 (4 px) past the edge: within a 4.5 px margin, beyond a 3.5 px one.
  EXPECT_TRUE(box_may_show(at(1.18f, 0, 0), clip, kWidth, kHeight, 4.5f));
  EXPECT_FALSE(box_may_show(at(1.18f, 0, 0), clip, kWidth, kHeight, 3.5f));
  EXPECT_FALSE(box_may_show(at(0, -1.3f, 0), clip, kWidth, kHeight, 4.0f));
  EXPECT_FALSE(box_may_show(at(0, 0, 1.2f), clip, kWidth, kHeight, 4.0f));   // beyond far
  EXPECT_FALSE(box_may_show(at(0, 0, -1.2f), clip, kWidth, kHeight, 4.0f));  // before near
  // Off the view's top right corner, every point outside it, but beyond the
  // right edge only at one end and the top only at the other: may show (the
  // plane test is conservative).
  const glm::mat4 diagonal = glm::translate(glm::mat4(1.0f), glm::vec3(1.2f, 1.2f, 0.0f)) *
                             glm::rotate(glm::mat4(1.0f), -0.785398f, glm::vec3(0, 0, 1));
  const PlacedBox off_corner{glm::vec3(-0.42f, -0.01f, 0.0f), glm::vec3(0.42f, 0.01f, 0.0f),
                             diagonal};
  EXPECT_TRUE(box_may_show(off_corner, clip, kWidth, kHeight, 0.0f));
  glm::mat4 broken(1.0f);
  broken[3][0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_TRUE(box_may_show(PlacedBox{glm::vec3(-0.1f), glm::vec3(0.1f), broken}, clip, kWidth,
                           kHeight, 4.0f));
}

}  // namespace
}  // namespace papilio::render::detail
