// The set drawn (issue "A world to fly in"): a box and a plate of the set, a
// quad standing for the butterfly. Every answer comes from an analytic ray
// cast in the test (slabs and planes), never from the renderer: where the box
// covers the image, where its shadow falls on the ground, where the
// butterfly's falls on the set and the set's on the butterfly, that the
// meadow goes beneath the set unchanged, and that style none draws no ground.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "render/renderer.h"
#include "render/test_scenes.h"
#include "scene/meadow_plants.h"

namespace papilio::render {
namespace {

using testing::pixel;

constexpr int kWidth = 320;
constexpr int kHeight = 180;
const glm::vec3 kSunDir = glm::normalize(glm::vec3(0.6f, 1.0f, 0.5f));

struct Box {
  glm::vec3 lo, hi;
};

// Distance along the ray to the box (slab test), or none.
std::optional<float> hit_box(const glm::vec3& origin, const glm::vec3& dir, const Box& b) {
  float t0 = 0.0f, t1 = 1e9f;
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(dir[k]) < 1e-9f) {
      if (origin[k] < b.lo[k] || origin[k] > b.hi[k]) return std::nullopt;
      continue;
    }
    float a = (b.lo[k] - origin[k]) / dir[k], c = (b.hi[k] - origin[k]) / dir[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  if (t0 > t1) return std::nullopt;
  return t0;
}

Box grown(const Box& b, float by_m) { return {b.lo - glm::vec3(by_m), b.hi + glm::vec3(by_m)}; }

// A box's 24 vertices with face normals, 12 triangles, outward.
scene::Mesh box_mesh(const Box& b, int material) {
  scene::Mesh mesh;
  mesh.name = "box";
  mesh.material = material;
  const glm::vec3 c = 0.5f * (b.lo + b.hi), h = 0.5f * (b.hi - b.lo);
  for (int axis = 0; axis < 3; ++axis)
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n(0.0f);
      n[axis] = static_cast<float>(sign);
      const glm::vec3 u(axis == 1 ? 1.0f : 0.0f, axis == 1 ? 0.0f : 1.0f, 0.0f);
      const glm::vec3 v = glm::cross(n, u);
      const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
      for (int k = 0; k < 4; ++k) {
        const float su = k == 1 || k == 2 ? 1.0f : -1.0f, sv = k >= 2 ? 1.0f : -1.0f;
        mesh.vertices.push_back({c + (n + su * u + sv * v) * h, n, {0.0f, 0.0f}});
      }
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  return mesh;
}

// The set's red box on the ground (mesh 0), a grey butterfly quad (mesh 1,
// 0.3 m square, normal up) and the set's grey plate (mesh 2, 0.8 m square).
const Box kBox{{-0.5f, 0.0f, -0.5f}, {0.5f, 1.0f, 0.5f}};
scene::Model set_model() {
  scene::Model model;
  scene::Material red;
  red.base_color = {0.8f, 0.08f, 0.08f, 1.0f};
  scene::Material grey;
  grey.base_color = {0.5f, 0.5f, 0.5f, 1.0f};
  grey.double_sided = true;
  model.materials = {red, grey};
  model.meshes.push_back(box_mesh(kBox, 0));
  model.meshes.push_back(testing::square_mesh(0.3f, 1));
  model.meshes.push_back(testing::square_mesh(0.8f, 1));
  return model;
}

scene::DrawItem set_item(int mesh, const glm::mat4& to_world) {
  scene::DrawItem item{mesh, to_world};
  item.part = scene::ModelPart::set;
  item.set_node = 0;
  return item;
}

scene::FrameDrawList base_frame() {
  scene::FrameDrawList f;
  f.camera.position_m = {2.5f, 2.0f, -3.0f};
  f.camera.view = glm::lookAt(f.camera.position_m, glm::vec3(0.0f, 0.4f, 0.0f), glm::vec3(0, 1, 0));
  f.camera.vertical_fov_rad = 0.8f;
  f.camera.projection = glm::perspective(0.8f, static_cast<float>(kWidth) / kHeight, 0.05f, 50.0f);
  f.environment.style = scene::EnvironmentStyle::checker;
  f.environment.filmic = false;
  f.environment.ground_height_m = 0.0f;
  f.environment.ground_linear_a = f.environment.ground_linear_b = glm::vec3(0.3f);
  f.sun.direction_to_sun = kSunDir;
  f.shadow_focus_m = glm::vec3(0.0f);
  f.shadow_radius_m = 3.0f;
  return f;
}

// The ray through pixel (x, y) (y down from the top), from the frame's camera.
struct Ray {
  glm::vec3 origin, dir;
};
Ray pixel_ray(const scene::FrameDrawList& f, int x, int y) {
  const glm::mat4 inverse = glm::inverse(f.camera.projection * f.camera.view);
  const float nx = (static_cast<float>(x) + 0.5f) / kWidth * 2.0f - 1.0f;
  const float ny = 1.0f - (static_cast<float>(y) + 0.5f) / kHeight * 2.0f;
  glm::vec4 far = inverse * glm::vec4(nx, ny, 1.0f, 1.0f);
  far /= far.w;
  return {f.camera.position_m, glm::normalize(glm::vec3(far) - f.camera.position_m)};
}

Image draw(const scene::Model& model, const scene::FrameDrawList& frame) {
  auto context = create_gl_context(GlBackend::osmesa);
  Renderer renderer(*context, model, {kWidth, kHeight, 4});
  return renderer.render(frame);
}

bool reddish(const std::uint8_t* p) { return p[0] > 2 * p[1] && p[0] > 2 * p[2]; }

double luminance(const std::uint8_t* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

TEST(SetDrawGLTest, TheBoxCoversThePixelsItsGeometryProjectsTo) {
  const scene::Model model = set_model();
  scene::FrameDrawList f = base_frame();
  f.items.push_back(set_item(0, glm::mat4(1.0f)));
  const Image image = draw(model, f);
  // A pixel is judged where a 1.5 px grown and shrunk box agree (edges are antialiased).
  int covered = 0, wrong = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Ray r = pixel_ray(f, x, y);
      const float px_m = 2.0f * std::tan(0.4f) / kHeight * 1.5f * 6.0f;  // 1.5 px at 6 m
      const bool inner = hit_box(r.origin, r.dir, grown(kBox, -px_m)).has_value();
      const bool outer = hit_box(r.origin, r.dir, grown(kBox, px_m)).has_value();
      if (inner != outer) continue;
      covered += inner;
      if (reddish(pixel(image, x, y)) != inner) ++wrong;
    }
  std::printf("box: %d pixels covered, %d judged wrong\n", covered, wrong);
  EXPECT_GT(covered, 3000);
  EXPECT_EQ(wrong, 0);
}

// Pixels whose ray meets the ground at a point the sun sees past `occluder`
// (sure: the occluder shrunk by 3 cm hides the sun; sure lit: grown by 3 cm
// it does not), and that no surface in `in_view` hides from the camera.
struct ShadowSplit {
  std::vector<std::pair<int, int>> shadowed, lit;
};
ShadowSplit split_ground(const scene::FrameDrawList& f, const Box& occluder,
                         const std::vector<Box>& in_view, float receiver_y_m,
                         const Box* receiver = nullptr) {
  ShadowSplit s;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Ray r = pixel_ray(f, x, y);
      if (!(r.dir.y < -1e-4f)) continue;
      const float t = (receiver_y_m - r.origin.y) / r.dir.y;
      const glm::vec3 p = r.origin + t * r.dir;
      // On the receiver's top, 3 cm from its edges.
      if (receiver && (p.x < receiver->lo.x + 0.03f || p.x > receiver->hi.x - 0.03f ||
                       p.z < receiver->lo.z + 0.03f || p.z > receiver->hi.z - 0.03f))
        continue;
      bool hidden = false;
      for (const Box& b : in_view) {
        const auto h = hit_box(r.origin, r.dir, grown(b, 0.02f));
        hidden = hidden || (h && *h < t - 0.02f);
      }
      if (hidden) continue;
      const glm::vec3 lifted = p + 1e-3f * kSunDir;
      if (hit_box(lifted, kSunDir, grown(occluder, -0.03f)))
        s.shadowed.push_back({x, y});
      else if (!hit_box(lifted, kSunDir, grown(occluder, 0.03f)))
        s.lit.push_back({x, y});
    }
  return s;
}

// Each shadowed pixel at most `dark` of its unshadowed twin, each lit one within 2 %.
void expect_shadow(const Image& with, const Image& without, const ShadowSplit& s, double dark,
                   const char* what) {
  int too_light = 0, changed = 0;
  for (auto [x, y] : s.shadowed)
    if (luminance(pixel(with, x, y)) > dark * luminance(pixel(without, x, y))) ++too_light;
  for (auto [x, y] : s.lit) {
    const double a = luminance(pixel(with, x, y)), b = luminance(pixel(without, x, y));
    if (std::fabs(a - b) > 0.02 * b + 1.0) ++changed;
  }
  std::printf("%s: %zu shadowed pixels (%d too light), %zu lit (%d changed)\n", what,
              s.shadowed.size(), too_light, s.lit.size(), changed);
  EXPECT_GT(s.shadowed.size(), 100u) << what;
  EXPECT_GT(s.lit.size(), 100u) << what;
  EXPECT_EQ(too_light, 0) << what;
  EXPECT_EQ(changed, 0) << what;
}

TEST(SetDrawGLTest, TheBoxShadowsTheGroundWhereTheSunCastsIt) {
  const scene::Model model = set_model();
  scene::FrameDrawList f = base_frame();
  f.items.push_back(set_item(0, glm::mat4(1.0f)));
  scene::FrameDrawList unshadowed = f;
  unshadowed.environment.shadows = false;
  const ShadowSplit s = split_ground(f, kBox, {kBox}, 0.0f);
  expect_shadow(draw(model, f), draw(model, unshadowed), s, 0.6, "the box on the ground");
}

TEST(SetDrawGLTest, TheButterflyShadowsTheSetAndTheSetTheButterfly) {
  const scene::Model model = set_model();
  // The butterfly's quad (0.6 m) 0.4 m over the box's top: its shadow on the top.
  const glm::vec3 quad_at(0.0f, 1.4f, 0.0f);
  const Box quad{quad_at - glm::vec3(0.3f, 0.001f, 0.3f), quad_at + glm::vec3(0.3f, 0.001f, 0.3f)};
  scene::FrameDrawList f = base_frame();
  f.items.push_back(set_item(0, glm::mat4(1.0f)));
  scene::FrameDrawList without = f;
  f.items.push_back({1, glm::scale(glm::translate(glm::mat4(1.0f), quad_at), glm::vec3(2.0f))});
  const ShadowSplit on_top = split_ground(f, quad, {quad}, kBox.hi.y, &kBox);
  expect_shadow(draw(model, f), draw(model, without), on_top, 0.6, "the butterfly on the set");
  // A crowd's butterflies have no map of their own: the sun's map alone shadows the set.
  f.far_stand_ins = without.far_stand_ins = true;
  expect_shadow(draw(model, f), draw(model, without), on_top, 0.6,
                "the butterfly on the set, in a crowd");

  // The set's plate (1 m) 0.7 m over the butterfly (0.75 m), towards the
  // sun: the butterfly in its shadow.
  const glm::vec3 low(-1.4f, 0.3f, 0.0f);
  const glm::vec3 plate_at = low + kSunDir * (0.7f / kSunDir.y);
  const Box plate{plate_at - glm::vec3(0.5f, 0.001f, 0.5f),
                  plate_at + glm::vec3(0.5f, 0.001f, 0.5f)};
  const Box butterfly{low - glm::vec3(0.375f, 0.001f, 0.375f),
                      low + glm::vec3(0.375f, 0.001f, 0.375f)};
  scene::FrameDrawList g = base_frame();
  g.items.push_back({1, glm::scale(glm::translate(glm::mat4(1.0f), low), glm::vec3(2.5f))});
  scene::FrameDrawList bare = g;
  g.items.push_back(
      set_item(2, glm::scale(glm::translate(glm::mat4(1.0f), plate_at), glm::vec3(1.25f))));
  const ShadowSplit on_butterfly = split_ground(g, plate, {plate}, low.y, &butterfly);
  // The whole quad is under the plate: no lit pixel on it to compare.
  int too_light = 0;
  const Image with = draw(model, g), plain = draw(model, bare);
  for (auto [x, y] : on_butterfly.shadowed)
    if (luminance(pixel(with, x, y)) > 0.6 * luminance(pixel(plain, x, y))) ++too_light;
  std::printf("the set on the butterfly: %zu shadowed pixels (%d too light)\n",
              on_butterfly.shadowed.size(), too_light);
  EXPECT_GT(on_butterfly.shadowed.size(), 100u);
  EXPECT_EQ(too_light, 0);
}

// With a set, the plants and the ground go beneath the composited layer
// instead of before it, and plants in front of it over it (renderer.cpp).
// Off the box the meadow must be what a frame without the set draws. On it,
// a pixel that no plant standing nearer than the box could reach (each
// plant's bounds, as plant_pass culls by, ray cast here) must be the box's;
// where a plant does show, it is the plant the frame without the set draws.
struct MeadowAndBox {
  int on_box = 0, not_red_unreachable = 0, plant_shown = 0, plant_as_without = 0;
  int off_box = 0, off_by_more_than_2 = 0, largest = 0;
};
// Each plant's bounds round the frame's camera, as plant_pass culls by.
std::vector<Box> plant_bounds(const scene::FrameDrawList& f) {
  const glm::vec2 camera_xz(f.camera.position_m.x, f.camera.position_m.z);
  std::vector<Box> plants;
  for (const scene::Plant& p :
       scene::plants_near(camera_xz, scene::kPlantRadiusM, f.environment.seed)) {
    const float h = p.height_m;
    const glm::vec3 foot(p.position_xz_m.x, f.environment.ground_height_m, p.position_xz_m.y);
    plants.push_back({foot - glm::vec3(0.5f * h, 0.0f, 0.5f * h),
                      foot + glm::vec3(0.5f * h, 1.1f * h, 0.5f * h)});
  }
  return plants;
}

// Whether some plant's bounds, grown by `by_m`, lie along `r` nearer than `t`.
bool a_plant_nearer(const std::vector<Box>& plants, const Ray& r, float t, float by_m) {
  for (const Box& plant : plants)
    if (const std::optional<float> tp = hit_box(r.origin, r.dir, grown(plant, by_m)))
      if (*tp < t) return true;
  return false;
}

MeadowAndBox meadow_and_box(const scene::FrameDrawList& bare, const Box& box) {
  scene::Model model = set_model();
  model.meshes[0] = box_mesh(box, 0);
  scene::FrameDrawList f = bare;
  f.items.push_back(set_item(0, glm::mat4(1.0f)));
  const Image with = draw(model, f), without = draw(model, bare);
  const std::vector<Box> plants = plant_bounds(f);
  const float px_m = 2.0f * std::tan(0.4f) / kHeight * 1.5f * 6.0f;  // 1.5 px at 6 m
  MeadowAndBox m;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Ray r = pixel_ray(f, x, y);
      int diff = 0;
      for (int c = 0; c < 3; ++c)
        diff = std::max(diff, std::abs(pixel(with, x, y)[c] - pixel(without, x, y)[c]));
      if (const std::optional<float> t = hit_box(r.origin, r.dir, grown(box, -px_m))) {
        ++m.on_box;
        const bool reachable = a_plant_nearer(plants, r, *t, px_m);
        if (reddish(pixel(with, x, y))) continue;
        m.not_red_unreachable += !reachable;
        ++m.plant_shown;
        m.plant_as_without += diff <= 8;
      } else if (!hit_box(r.origin, r.dir, grown(box, px_m))) {
        ++m.off_box;
        m.largest = std::max(m.largest, diff);
        m.off_by_more_than_2 += diff > 2;
      }
    }
  std::printf(
      "meadow and set: %d pixels on the box (%d show a plant, %d as without the set; %d not red "
      "where no plant reaches), %d off it (%d off by more than 2, largest %d)\n",
      m.on_box, m.plant_shown, m.plant_as_without, m.not_red_unreachable, m.off_box,
      m.off_by_more_than_2, m.largest);
  return m;
}

scene::FrameDrawList meadow_frame() {
  scene::FrameDrawList f = base_frame();
  f.environment.style = scene::EnvironmentStyle::meadow;
  f.environment.shadows = false;  // the box's shadow would change the ground
  return f;
}

TEST(SetDrawGLTest, TheMeadowGoesBeneathTheSetAndIsUnchangedAroundIt) {
  const MeadowAndBox m = meadow_and_box(meadow_frame(), kBox);
  EXPECT_GT(m.on_box, 3000);
  EXPECT_EQ(m.not_red_unreachable, 0);
  EXPECT_GT(m.off_box, 40000);
  // The golden images' tolerance (tests/golden/golden_image.h): blended
  // under, front to back, the plants' overlapping edges round differently
  // in a few pixels (measured: 54 of 52457 by more than 2, largest 4).
  EXPECT_LE(m.largest, 8);
  EXPECT_LE(m.off_by_more_than_2, m.off_box / 200);
}

// The meadow seen low, 20 cm over the ground, towards a wall 3 m off.
const Box kWall{{-3.0f, 0.0f, 0.0f}, {3.0f, 1.5f, 0.2f}};
scene::FrameDrawList low_meadow_frame() {
  scene::FrameDrawList f = meadow_frame();
  f.camera.position_m = {0.0f, 0.2f, -3.0f};
  f.camera.view = glm::lookAt(f.camera.position_m, glm::vec3(0.0f, 0.35f, 0.0f), {0, 1, 0});
  return f;
}

// The wall stands behind many plants: they are drawn over it, as they are
// over the ground without it, and none of those behind it shows.
TEST(SetDrawGLTest, PlantsInFrontOfTheSetAreDrawnOverIt) {
  const MeadowAndBox m = meadow_and_box(low_meadow_frame(), kWall);
  EXPECT_GT(m.on_box, 20000);
  EXPECT_EQ(m.not_red_unreachable, 0);
  EXPECT_GT(m.plant_shown, 1000);
  // A blade is a pixel or two wide here, so most of its pixels are edges,
  // blended over red rather than over the ground (measured: 594 of 1920
  // within 8); its inner pixels are the same as without the set.
  EXPECT_GT(m.plant_as_without, m.plant_shown / 4);
}

// A trail low across the meadow, between the camera and a wall of the set:
// the plants behind it must not cover it (its depth marks its pixels), only
// those that could stand nearer, from each plant's bounds ray cast here. Its
// pixels are those the same frame over the plain checker ground shows wholly
// in its colour.
TEST(SetDrawGLTest, PlantsBehindTheTrailDoNotCoverIt) {
  scene::FrameDrawList f = low_meadow_frame();
  const float trail_z = -1.5f;
  f.trail.points_m = {{-2.0f, 0.12f, trail_z}, {2.0f, 0.12f, trail_z}};
  f.trail.color_linear = {0.0f, 0.0f, 1.0f, 1.0f};
  f.trail.width_px = 3.0f;
  scene::Model model = set_model();
  model.meshes[0] = box_mesh(kWall, 0);
  f.items.push_back(set_item(0, glm::mat4(1.0f)));
  scene::FrameDrawList plain = f;
  plain.environment.style = scene::EnvironmentStyle::checker;
  const Image with = draw(model, f), trail = draw(model, plain);
  const std::vector<Box> plants = plant_bounds(f);
  const float px_m = 2.0f * std::tan(0.4f) / kHeight * 1.5f * 1.5f;  // 1.5 px at 1.5 m
  // The trail's own colour: a pixel it covers whole (its edges blend).
  auto blue = [](const std::uint8_t* p) { return p[0] < 8 && p[1] < 8 && p[2] > 240; };
  int on_trail = 0, covered_from_behind = 0, covered_from_in_front = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!blue(pixel(trail, x, y))) continue;
      ++on_trail;
      if (blue(pixel(with, x, y))) continue;
      const Ray r = pixel_ray(f, x, y);
      const float t = (trail_z - r.origin.z) / r.dir.z;
      ++(a_plant_nearer(plants, r, t, px_m) ? covered_from_in_front : covered_from_behind);
    }
  std::printf(
      "the trail over the meadow: %d pixels, %d covered by a plant in front, %d by one "
      "behind\n",
      on_trail, covered_from_in_front, covered_from_behind);
  EXPECT_GT(on_trail, 500);
  EXPECT_EQ(covered_from_behind, 0);
}

TEST(SetDrawGLTest, StyleNoneDrawsTheSkyWhereTheGroundWouldBe) {
  const scene::Model model = set_model();
  scene::FrameDrawList f = base_frame();
  f.environment.style = scene::EnvironmentStyle::none;
  f.items.push_back(set_item(0, glm::mat4(1.0f)));
  const Image image = draw(model, f);
  // Below the horizon and off the box: the sky's horizon colour, bluish,
  // with no ground (grey, r = g = b) and no shadow on it.
  int ground = 0, sky = 0, box = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const Ray r = pixel_ray(f, x, y);
      if (hit_box(r.origin, r.dir, grown(kBox, 0.05f))) {
        box += reddish(pixel(image, x, y));
        continue;
      }
      if (!(r.dir.y < -0.01f)) continue;
      ++ground;
      const std::uint8_t* p = pixel(image, x, y);
      sky += p[2] > p[0] + 10;
    }
  std::printf("style none: %d pixels below the horizon, %d of them sky; %d of the box\n", ground,
              sky, box);
  EXPECT_GT(ground, 10000);
  EXPECT_EQ(sky, ground);
  EXPECT_GT(box, 3000);
}

}  // namespace
}  // namespace papilio::render
