// The cast's set-up: how far each member reaches, from its own model and
// wings, for keeping it clear of the set (plan/clearance.h).
#include "clip/cast.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "clip/flight.h"
#include "io/export/gltf_writer.h"
#include "io/model/model_import.h"
#include "io/scene/scene_file.h"
#include "physics/simulation.h"
#include "plan/body_position.h"
#include "support/box_mesh.h"
#include "support/box_set.h"
#include "support/model_test_util.h"

namespace papilio::clip {
namespace {

TEST(Cast, EachMemberReachesAsItsOwnModelAndWingsDo) {
  const auto dir = test::scratch_dir("cast");
  // The bundled butterfly at twice its size, as an instance's own model.
  scene::Model big = io::load_model(test::butterfly_asset());
  for (scene::ModelNode& n : big.nodes) n.local_transform[3] *= glm::vec4(2, 2, 2, 1);
  for (scene::Mesh& m : big.meshes)
    for (scene::Vertex& v : m.vertices) v.position *= 2.0f;
  io::write_gltf(big, dir / "big.glb", io::GltfFormat::glb);
  io::SceneConfig scene = io::parse_scene(
      "[[path.waypoint]]\nposition_m = [0.0, 0.0, 3.0]\n"
      "[[butterfly_instance]]\nname = \"small\"\npath = \"scene\"\n"
      "[[butterfly_instance]]\nname = \"big\"\npath = \"scene\"\nstart_m = [1, 0, 0]\n"
      "model_file = \"big.glb\"\n"
      "[[butterfly_instance]]\nname = \"long\"\npath = \"scene\"\nstart_m = [-1, 0, 0]\n"
      "wing_length_m = 0.08\n",
      "test.toml");
  scene.source_dir = dir.string();
  const CastSetup s = set_up_cast(scene);
  ASSERT_EQ(s.reach_m.size(), 3u);
  const BoundModel own = load_bound_model(scene);
  EXPECT_DOUBLE_EQ(s.reach_m[0], butterfly_reach_m(own, scene.flight));
  EXPECT_GT(s.reach_m[1], s.reach_m[0]);          // the big model's hinges and body
  EXPECT_GT(s.reach_m[2], s.reach_m[0] + 0.025);  // 3 cm longer wings
}

// A wall 2 m wide and 1.6 m tall across z = 3 m, 20 cm thick, as the set.
const glm::dvec3 kWallLo(-1.0, -1.0, 2.9), kWallHi(1.0, 0.6, 3.1);

struct Measured {
  double clearance_m = 1e9;  // least, from the extent to the wall's box or the ground
  double goal_miss_m = 1e9;
  std::optional<glm::dvec3> crossing;  // where it passes z = 3 m
};
Measured measure(const CastFlights& flown, std::size_t k, const glm::dvec3& goal) {
  const double reach_m = 0.0577;
  Measured m;
  const glm::dvec3 start = plan::body_position_m(flown.members[k].start);
  physics::run_flight(flown.flights[k], [&](std::int64_t, double, const physics::State& x) {
    const glm::dvec3 p = start + plan::body_position_m(x);
    m.clearance_m =
        std::min({m.clearance_m, test::box_distance(p, kWallLo, kWallHi) - reach_m, p.y + 1.0});
    m.goal_miss_m = std::min(m.goal_miss_m, glm::distance(p, goal));
    if (!m.crossing && p.z >= 3.0) m.crossing = p;
  });
  return m;
}

// The cast of `scene_text` (its [set] the wall, as wall.glb beside it), flown.
CastFlights fly_by_the_wall(const std::string& scene_text, const char* scratch) {
  const auto dir = test::scratch_dir(scratch);
  test::write_box_set(dir / "wall.glb", "wall", kWallLo, kWallHi);
  io::SceneConfig scene = io::parse_scene(
      "[environment]\nground_height_m = -1.0\n[set]\nfile = \"wall.glb\"\n" + scene_text,
      "test.toml");
  scene.source_dir = dir.string();
  return fly_cast(scene);
}

// Member k at least the 1 cm clearance from the wall and the ground on every
// RK4 step, and within 5 cm of `goal`; where it crosses z = 3 m.
glm::dvec3 expect_clear_and_met(const CastFlights& flown, std::size_t k, const glm::dvec3& goal) {
  const Measured m = measure(flown, k, goal);
  EXPECT_TRUE(m.crossing) << flown.members[k].name;
  const glm::dvec3 crossing = m.crossing.value_or(glm::dvec3(1e9));
  std::printf("%s: closest %.4f m, waypoint missed by %.4f m, passes z = 3 at (%.2f, %.2f)\n",
              flown.members[k].name.c_str(), m.clearance_m, m.goal_miss_m, crossing.x, crossing.y);
  EXPECT_GE(m.clearance_m, 0.01 - 1e-4) << flown.members[k].name;
  EXPECT_LT(m.goal_miss_m, 0.05) << flown.members[k].name;
  return crossing;
}

// An instance on a path of its own through a wall is routed round it as one
// butterfly is; every RK4 step of its flight measured against the wall's box
// here, and its waypoint still met. Its neighbour, clear, flies straight.
TEST(Cast, AnInstanceOnItsOwnPathIsRoutedRoundTheSet) {
  const CastFlights flown = fly_by_the_wall(
      "[[butterfly_instance]]\nname = \"red\"\n[butterfly_instance.path]\n"
      "[[butterfly_instance.path.waypoint]]\nposition_m = [0.0, 0.0, 6.0]\n"
      "[[butterfly_instance]]\nname = \"blue\"\nstart_m = [3.0, 0.0, 0.0]\n"
      "[butterfly_instance.path]\n"
      "[[butterfly_instance.path.waypoint]]\nposition_m = [3.0, 0.0, 6.0]\n",
      "cast_routed");
  ASSERT_EQ(flown.flights.size(), 2u);
  const glm::dvec3 red = expect_clear_and_met(flown, 0, {0.0, 0.0, 6.0});
  expect_clear_and_met(flown, 1, {3.0, 0.0, 6.0});
  // Round the wall's end or over its top, with room for the wings.
  const double reach_m = 0.0577;
  EXPECT_TRUE(std::fabs(red.x) > 1.0 + reach_m || red.y > 0.6 + reach_m);
}

// Two instances on the scene's shared path, 40 cm apart, and the wall in
// their way: the path is routed once for both, so each shifted copy passes
// clear on every RK4 step, each meets its own shifted waypoint, and they
// cross the wall's plane still side by side.
TEST(Cast, MembersOnTheScenesSharedPathAreRoutedRoundTheSetTogether) {
  const CastFlights flown = fly_by_the_wall(
      "[[path.waypoint]]\nposition_m = [0.0, 0.0, 6.0]\n"
      "[[butterfly_instance]]\nname = \"red\"\npath = \"scene\"\n"
      "[[butterfly_instance]]\nname = \"blue\"\npath = \"scene\"\nstart_m = [0.4, 0.0, 0.0]\n",
      "cast_shared_routed");
  ASSERT_EQ(flown.flights.size(), 2u);
  const glm::dvec3 red = expect_clear_and_met(flown, 0, {0.0, 0.0, 6.0});
  const glm::dvec3 blue = expect_clear_and_met(flown, 1, {0.4, 0.0, 6.0});
  // One route, shifted: blue passes 40 cm to red's side, within 5 cm.
  EXPECT_NEAR(blue.x - red.x, 0.4, 0.05);
  EXPECT_NEAR(blue.y - red.y, 0.0, 0.05);
}

}  // namespace
}  // namespace papilio::clip
