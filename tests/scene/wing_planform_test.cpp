// The model's own wing planform (scene/wing_planform.h) against shapes whose
// chord and moments are known: the paper's widening and narrowing triangles
// (MODEL.md §2: S2 = W L³/4 and W L³/12), a fore- and hindwing that overlap
// (their union, counted once), and a texture whose alpha cuts half away.
#include "scene/wing_planform.h"

#include <cmath>

#include <gtest/gtest.h>

#include "physics/wing_shape.h"
#include "support/input_error_of.h"
#include "toy_model.h"

namespace papilio::scene {
namespace {

constexpr float kL = 0.055f, kW = 0.05f;

Mesh triangles(std::vector<glm::vec3> corners, std::vector<glm::vec2> uvs = {}) {
  Mesh m;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    Vertex v;
    v.position = corners[i];
    if (!uvs.empty()) v.uv = uvs[i];
    m.vertices.push_back(v);
    m.indices.push_back(static_cast<std::uint32_t>(i));
  }
  return m;
}

// Both wings the same shape, mirrored: +x from the left hinge, -x from the right.
Model with_wings(const std::vector<glm::vec3>& left) {
  Model m = testing::toy_model();
  m.materials.push_back(Material{});
  std::vector<glm::vec3> right = left;
  for (glm::vec3& p : right) p.x = -p.x;
  m.meshes[1] = triangles(left);
  m.meshes[2] = triangles(right);
  return m;
}

double relative(double got, double want) { return std::abs(got - want) / want; }

TEST(WingPlanform, TheWideningTriangleHasThePapersMoments) {
  // Chord W x_s / L: a triangle from the hinge to a tip edge W long.
  const Model m = with_wings({{0, 0, 0}, {kL, 0, -kW / 2}, {kL, 0, kW / 2}});
  const WingPlanforms w = measure_wing_planforms(m, testing::kBinding);
  EXPECT_NEAR(w.left.span_m, kL, kL / 2048 + 1e-9);
  EXPECT_LT(relative(w.left.area_m2, kW * kL / 2), 1e-3);
  const physics::SpanMoments s =
      physics::span_moments(physics::chord_function(w.mean), w.mean.span_m);
  const double L = kL, W = kW;
  std::printf("widening: S2 %.6e (W L^3/4 = %.6e), S3 %.6e (W L^4/5 = %.6e)\n", s.s2_m4,
              W * L * L * L / 4, s.s3_m5, W * L * L * L * L / 5);
  EXPECT_LT(relative(s.s2_m4, W * L * L * L / 4), 1e-3);
  EXPECT_LT(relative(s.s3_m5, W * L * L * L * L / 5), 1e-3);
}

TEST(WingPlanform, TheNarrowingTriangleHasThePapersMoments) {
  // Chord W (1 - x_s / L): the root edge W long, the tip a point.
  const Model m = with_wings({{0, 0, -kW / 2}, {0, 0, kW / 2}, {kL, 0, 0}});
  const WingPlanforms w = measure_wing_planforms(m, testing::kBinding);
  const physics::SpanMoments s =
      physics::span_moments(physics::chord_function(w.mean), w.mean.span_m);
  const double L = kL, W = kW;
  EXPECT_LT(relative(s.s2_m4, W * L * L * L / 12), 2e-3);
  EXPECT_LT(relative(s.s3_m5, W * L * L * L * L / 20), 2e-3);
}

TEST(WingPlanform, AForeAndHindwingCountTheirOverlapOnce) {
  // Two squares 2 cm on a side under the left wing, overlapping by 1 cm along
  // the body: their union is 2 cm x 3 cm. The right wing a plain square.
  Model m = testing::toy_model();
  m.materials.push_back(Material{});
  auto square = [](float x0, float z0, float side) {
    return triangles({{x0, 0, z0},
                      {x0 + side, 0, z0},
                      {x0 + side, 0, z0 + side},
                      {x0, 0, z0},
                      {x0 + side, 0, z0 + side},
                      {x0, 0, z0 + side}});
  };
  m.meshes[1] = square(0, 0, 0.02f);
  m.meshes.push_back(square(0, -0.01f, 0.02f));
  m.nodes.push_back({"hindwing_left", 2, glm::mat4(1.0f), {3}});  // under wing_left
  m.meshes[2] = square(-0.02f, 0, 0.02f);
  const WingPlanforms w = measure_wing_planforms(m, testing::kBinding);
  EXPECT_LT(relative(w.left.area_m2, 0.02 * 0.03), 2e-3);
  EXPECT_LT(relative(w.right.area_m2, 0.02 * 0.02), 2e-3);
  EXPECT_LT(relative(w.mean.chord_m[1000], 0.025), 2e-3);  // (3 cm + 2 cm) / 2
}

TEST(WingPlanform, TheTexturesAlphaCutsTheOutline) {
  // A 2 cm square whose texture is opaque on one half of u only.
  Model m = testing::toy_model();
  Material cut;
  cut.texture = 0;
  cut.alpha_cutoff = 0.5f;
  m.materials.push_back(cut);
  Image t;
  t.width = 4;
  t.height = 4;
  t.rgba.assign(4 * 4 * 4, 255);
  for (int y = 0; y < 4; ++y)
    for (int x = 2; x < 4; ++x) t.rgba[(static_cast<std::size_t>(y) * 4 + x) * 4 + 3] = 0;
  m.textures.push_back(t);
  const std::vector<glm::vec2> uv = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  m.meshes[1] = triangles(
      {{0, 0, 0}, {0.02f, 0, 0}, {0.02f, 0, 0.02f}, {0, 0, 0}, {0.02f, 0, 0.02f}, {0, 0, 0.02f}},
      uv);
  m.meshes[2] = m.meshes[1];
  for (Vertex& v : m.meshes[2].vertices) v.position.x = -v.position.x;
  const WingPlanforms w = measure_wing_planforms(m, testing::kBinding);
  EXPECT_NEAR(w.left.span_m, 0.01, 1e-4);  // u < 0.5 is kept: the half nearer the hinge
  EXPECT_LT(relative(w.left.area_m2, 0.01 * 0.02), 3e-3);
}

TEST(WingPlanform, AModelWithoutWingsIsRefusedNamingWhatIsMissing) {
  Model m = with_wings({{0, 0, 0}, {kL, 0, -kW / 2}, {kL, 0, kW / 2}});
  EXPECT_NE(papilio::testing::input_error_of([&] {
              measure_wing_planforms(m, {1, -1, 3});
            }).find("bind both"),
            std::string::npos);
  m.meshes[1] = Mesh{};
  EXPECT_NE(papilio::testing::input_error_of([&] {
              measure_wing_planforms(m, testing::kBinding);
            }).find("the wing node 'wing_left' has no triangles"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::scene
