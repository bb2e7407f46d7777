// The far stand-ins (render/model/flat_stand_in.h, render/model/clustered_stand_in.h) and
// the instance culling and sizing (render/model/instances.h): CPU only.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "render/model/clustered_stand_in.h"
#include "render/model/flat_stand_in.h"
#include "render/model/instances.h"

namespace papilio::render::detail {
namespace {

// A flat n x n grid in the x-z plane over [0, 1] m, its UVs x/2+0.25 and
// z/2+0.25 (the middle half of the texture), fanned into 2 (n-1)^2 triangles.
scene::Mesh grid_sheet(int n) {
  scene::Mesh m;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float x = static_cast<float>(i) / static_cast<float>(n - 1);
      const float z = static_cast<float>(j) / static_cast<float>(n - 1);
      m.vertices.push_back(
          {{x, 0.0f, z}, {0.0f, 1.0f, 0.0f}, {0.5f * x + 0.25f, 0.5f * z + 0.25f}});
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * n + i);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(n), d = c + 1;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  return m;
}

// A 64x64 texture: alpha 255 inside the given texel box, 0 elsewhere.
Image alpha_box(int x0, int y0, int x1, int y1) {
  Image t;
  t.width = t.height = 64;
  t.rgba.assign(64 * 64 * 4, 200);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      t.rgba[(static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x)) * 4 + 3] =
          x >= x0 && x < x1 && y >= y0 && y < y1 ? 255 : 0;
  return t;
}

scene::Material alpha_cut() {
  scene::Material m;
  m.texture = 0;
  m.alpha_cutoff = 0.5f;
  m.double_sided = true;
  return m;
}

TEST(FlatStandIn, IsTheSheetsQuadWithItsOwnUvsAndNormal) {
  const scene::Mesh sheet = grid_sheet(9);          // 128 triangles
  const Image texture = alpha_box(16, 16, 48, 48);  // opaque exactly under the sheet's UVs
  const auto quad = flat_stand_in(sheet, alpha_cut(), &texture);
  ASSERT_TRUE(quad.has_value());
  ASSERT_EQ(quad->indices.size(), 6u);
  ASSERT_EQ(quad->vertices.size(), 4u);
  for (const scene::Vertex& v : quad->vertices) {
    // The corners are the sheet's, and each keeps the sheet's UV mapping.
    EXPECT_NEAR(v.position.y, 0.0f, 1e-6f);
    EXPECT_NEAR(std::min(std::abs(v.position.x), std::abs(v.position.x - 1.0f)), 0.0f, 1e-5f);
    EXPECT_NEAR(std::min(std::abs(v.position.z), std::abs(v.position.z - 1.0f)), 0.0f, 1e-5f);
    EXPECT_NEAR(v.uv.x, 0.5f * v.position.x + 0.25f, 1e-5f);
    EXPECT_NEAR(v.uv.y, 0.5f * v.position.z + 0.25f, 1e-5f);
    EXPECT_NEAR(v.normal.y, 1.0f, 1e-5f);
  }
  // Wound as the sheet: its first triangle's normal and the quad's agree.
  auto normal = [](const scene::Mesh& m) {
    const glm::vec3 a = m.vertices[m.indices[0]].position, b = m.vertices[m.indices[1]].position,
                    c = m.vertices[m.indices[2]].position;
    return glm::cross(b - a, c - a);
  };
  EXPECT_GT(glm::dot(normal(sheet), normal(*quad)), 0.0f);
}

TEST(FlatStandIn, IsNotMadeWhereItWouldShowMoreThanTheMesh) {
  // Alpha that keeps texels the sheet does not cover (a quarter of it removed).
  scene::Mesh notched = grid_sheet(9);
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t < notched.indices.size(); t += 3) {
    const glm::vec3 p = (notched.vertices[notched.indices[t]].position +
                         notched.vertices[notched.indices[t + 1]].position +
                         notched.vertices[notched.indices[t + 2]].position) /
                        3.0f;
    if (p.x > 0.5f && p.z > 0.5f) continue;
    kept.insert(kept.end(), notched.indices.begin() + static_cast<std::ptrdiff_t>(t),
                notched.indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
  }
  notched.indices = kept;
  const Image texture = alpha_box(16, 16, 48, 48);
  EXPECT_FALSE(flat_stand_in(notched, alpha_cut(), &texture).has_value());
  // The same sheet with the notch cut out of the alpha too: exact again.
  Image cut = texture;
  for (int y = 32; y < 64; ++y)
    for (int x = 32; x < 64; ++x)
      cut.rgba[(static_cast<std::size_t>(y) * 64 + static_cast<std::size_t>(x)) * 4 + 3] = 0;
  EXPECT_TRUE(flat_stand_in(notched, alpha_cut(), &cut).has_value());
}

TEST(FlatStandIn, IsNotMadeForCurvedOrUntexturedOrOpaqueMeshes) {
  const Image texture = alpha_box(16, 16, 48, 48);
  scene::Mesh bent = grid_sheet(9);
  for (scene::Vertex& v : bent.vertices) v.position.y = 0.05f * v.position.x * v.position.x;
  EXPECT_FALSE(flat_stand_in(bent, alpha_cut(), &texture).has_value());
  EXPECT_FALSE(flat_stand_in(grid_sheet(9), alpha_cut(), nullptr).has_value());
  scene::Material opaque = alpha_cut();
  opaque.alpha_cutoff = 0.0f;
  EXPECT_FALSE(flat_stand_in(grid_sheet(9), opaque, &texture).has_value());
  // UVs that do not follow the plane (a twist) cannot be one quad's.
  scene::Mesh twisted = grid_sheet(9);
  for (scene::Vertex& v : twisted.vertices) v.uv.x += 0.1f * v.position.x * v.position.z;
  EXPECT_FALSE(flat_stand_in(twisted, alpha_cut(), &texture).has_value());
}

// A UV sphere of radius 1 cm: `rings` x `segments` quads.
scene::Mesh sphere(int rings, int segments) {
  scene::Mesh m;
  const double r = 0.01;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      const double th = std::numbers::pi * i / rings, ph = 2 * std::numbers::pi * j / segments;
      const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      m.vertices.push_back({glm::vec3(r) * n, n, {float(j) / segments, float(i) / rings}});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const auto a = static_cast<std::uint32_t>(i * (segments + 1) + j);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(segments + 1), d = c + 1;
      m.indices.insert(m.indices.end(), {a, b, c, b, d, c});
    }
  return m;
}

TEST(ClusteredStandIn, KeepsTheShapeWithAFractionOfTheTriangles) {
  const scene::Mesh ball = sphere(24, 48);  // 2304 triangles
  const auto far = clustered_stand_in(ball, 8);
  ASSERT_TRUE(far.has_value());
  EXPECT_LT(far->indices.size() * 4, ball.indices.size());  // under a quarter
  EXPECT_GT(far->indices.size(), 3u * 40u);                 // still a closed-ish shape
  // Every new vertex is a mean of a cell's: within a cell's diagonal of the surface.
  const double cell_m = 0.02 / 8;
  for (const scene::Vertex& v : far->vertices) {
    EXPECT_NEAR(glm::length(glm::dvec3(v.position)), 0.01, std::sqrt(3.0) * cell_m);
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
  }
  for (std::uint32_t i : far->indices) EXPECT_LT(i, far->vertices.size());
}

TEST(ClusteredStandIn, IsNotMadeWhenItSavesLittle) {
  // Two triangles: nothing to merge.
  scene::Mesh two = grid_sheet(2);
  EXPECT_FALSE(clustered_stand_in(two, 8).has_value());
  EXPECT_FALSE(clustered_stand_in(scene::Mesh{}, 8).has_value());
}

TEST(Instances, ABoxIsCulledOnlyWhenWhollyOutsideOnePlane) {
  const glm::mat4 camera = glm::perspective(0.6f, 16.0f / 9.0f, 0.1f, 100.0f) *
                           glm::lookAt(glm::vec3(0, 0, 0), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
  const glm::vec3 lo(-0.05f), hi(0.05f);
  auto at = [](glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); };
  EXPECT_TRUE(box_in_view(lo, hi, at({0, 0, -5}), camera));
  EXPECT_FALSE(box_in_view(lo, hi, at({0, 0, 5}), camera));     // behind
  EXPECT_FALSE(box_in_view(lo, hi, at({10, 0, -5}), camera));   // right of the view
  EXPECT_FALSE(box_in_view(lo, hi, at({0, 0, -200}), camera));  // beyond the far plane
  // Straddling the left edge: some corner is inside.
  const float edge_x = 5.0f * std::tan(0.3f) * 16.0f / 9.0f;
  EXPECT_TRUE(box_in_view(lo, hi, at({-edge_x - 0.04f, 0, -5}), camera));
  EXPECT_FALSE(box_in_view(lo, hi, at({-edge_x - 0.2f, 0, -5}), camera));
}

TEST(Instances, ProjectedRadiusIsTheSpheresOnScreen) {
  const float fov = 0.6f;
  const glm::mat4 camera = glm::perspective(fov, 16.0f / 9.0f, 0.1f, 100.0f);
  const glm::vec3 lo(-0.03f, -0.04f, 0.0f), hi(0.03f, 0.04f, 0.0f);  // radius 5 cm
  const glm::mat4 at4 = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -4));
  // 720 px over 2 tan(fov/2) at 4 m: 0.05 m is 0.05 / (4 tan 0.3) * 360 px.
  EXPECT_NEAR(projected_radius_px(lo, hi, at4, camera, 720), 0.05 / (4 * std::tan(0.3)) * 360.0,
              1e-3);
  // Twice the size, twice the radius; behind the camera: infinite (never far).
  const glm::mat4 big = glm::scale(at4, glm::vec3(2.0f));
  EXPECT_NEAR(projected_radius_px(lo, hi, big, camera, 720),
              2 * projected_radius_px(lo, hi, at4, camera, 720), 1e-3);
  EXPECT_TRUE(std::isinf(projected_radius_px(lo, hi, glm::mat4(1.0f), camera, 720)));  // at it
  const glm::mat4 behind = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 4));
  EXPECT_TRUE(std::isinf(projected_radius_px(lo, hi, behind, camera, 720)));
  // An orthographic sun view 6 m across on a 1024 map: 5 cm is 8.53 texels.
  const glm::mat4 sun = glm::ortho(-3.0f, 3.0f, -3.0f, 3.0f, -10.0f, 10.0f);
  EXPECT_NEAR(projected_radius_px(lo, hi, glm::mat4(1.0f), sun, 1024), 0.05 / 3.0 * 512, 1e-3);
}

}  // namespace
}  // namespace papilio::render::detail
