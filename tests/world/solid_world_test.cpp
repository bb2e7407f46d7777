// The solid world against distances worked out here, not by the library
// under test: a closed box, an open sheet and the ground plane.
#include "world/solid_world.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "support/box_mesh.h"

namespace papilio::world {
namespace {

using test::box_mesh;

// The distance from p to the box's surface, from either side.
double box_surface_distance(glm::dvec3 p, glm::dvec3 lo, glm::dvec3 hi) {
  if (const double outside = test::box_distance(p, lo, hi); outside > 0) return outside;
  const glm::dvec3 in = glm::min(p - lo, hi - p);
  return std::min({in.x, in.y, in.z});
}

TEST(SolidWorld, DistancesToABoxAndTheGroundAreTheAnalyticOnes) {
  const glm::dvec3 lo(-1.0, 0.0, 2.0), hi(1.0, 1.5, 2.2);  // a wall 2 m wide, 1.5 m tall
  const SolidWorld world({box_mesh("wall", lo, hi)}, 0.0);
  EXPECT_EQ(world.triangle_count(), 12u);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> x(-3, 3), y(0.01, 3), z(-1, 5);
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 p(x(random), y(random), z(random));
    const double expected = std::min(box_surface_distance(p, lo, hi), p.y);
    const NearestSurface n = world.nearest(p);
    // Float vertices: within a few µm at these sizes.
    ASSERT_NEAR(n.distance_m, expected, 1e-5) << p.x << " " << p.y << " " << p.z;
    EXPECT_NEAR(glm::length(n.point_m - p), n.distance_m, 1e-9);
    EXPECT_EQ(n.name, expected == p.y ? "ground" : "wall");
  }
}

TEST(SolidWorld, NearestLooksOnlyWithinTheRadiusGiven) {
  const SolidWorld world({box_mesh("stone", {0, 0, 0}, {1, 1, 1})}, -10.0);
  const NearestSurface far = world.nearest({0.5, 3.0, 0.5}, 1.0);
  EXPECT_TRUE(far.name.empty());
  const NearestSurface near = world.nearest({0.5, 3.0, 0.5}, 2.5);
  EXPECT_EQ(near.name, "stone");
  EXPECT_NEAR(near.distance_m, 2.0, 1e-6);
  EXPECT_NEAR(near.point_m.y, 1.0, 1e-6);
}

TEST(SolidWorld, InsideAClosedMeshOrBelowTheGroundButNotBehindASheet) {
  SolidMesh sheet;  // a fence board with no thickness: no inside
  sheet.name = "board";
  sheet.positions_m = {{-1, 0, 5}, {1, 0, 5}, {-1, 2, 5}, {1, 2, 5}};
  sheet.indices = {0, 1, 2, 1, 3, 2};
  const SolidWorld world(
      {box_mesh("box", {-1, 0, 2}, {1, 1.5, 3}), sheet, box_mesh("far box", {5, 0, 5}, {6, 1, 6})},
      0.0);
  EXPECT_EQ(world.inside_of({0, 0.75, 2.5}), "box");
  EXPECT_EQ(world.inside_of({5.5, 0.5, 5.5}), "far box");
  EXPECT_EQ(world.inside_of({0, 1.0, 2.001}), "box");  // a millimetre in
  EXPECT_EQ(world.inside_of({0, 1.0, 1.999}), "");     // a millimetre out
  EXPECT_EQ(world.inside_of({0, 1.0, 4.9}), "");       // in front of the board
  EXPECT_EQ(world.inside_of({0, 1.0, 5.1}), "");       // behind it
  EXPECT_EQ(world.inside_of({0, -0.1, 0}), "ground");
  EXPECT_FALSE(world.inside({0, 2.0, 0}));
}

TEST(SolidWorld, ANodeSplitIntoMeshesByMaterialStillHasAnInside) {
  // assimp splits a node's mesh by material: the box's top apart from the rest.
  SolidMesh box = box_mesh("crate", {0, 0, 0}, {1, 1, 1});
  SolidMesh top = box;
  box.indices.erase(box.indices.begin() + 18, box.indices.begin() + 24);  // faces 6-7: y = 1
  top.indices.assign(top.indices.begin() + 18, top.indices.begin() + 24);
  const SolidWorld world({box, top}, -10.0);
  EXPECT_EQ(world.inside_of({0.5, 0.5, 0.5}), "crate");
  const SolidWorld alone({box}, -10.0);  // open at the top: no inside
  EXPECT_EQ(alone.inside_of({0.5, 0.5, 0.5}), "");
}

TEST(SolidWorld, RefusesIndicesPastTheVertices) {
  SolidMesh bad;
  bad.name = "torn";
  bad.positions_m = {{0, 0, 0}, {1, 0, 0}};
  bad.indices = {0, 1, 2};
  try {
    const SolidWorld world({bad}, 0.0);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'torn'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace papilio::world
