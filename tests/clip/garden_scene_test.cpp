// The worked garden scene (docs/scenes/garden.toml over assets/garden.glb):
// planned as a user would, then flown step by step and measured against the
// fence's posts and rails and the ground, placed here from the garden's own
// dimensions (src/tools/garden_model.h), not through the library.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "clip/flight.h"
#include "io/scene/scene_file.h"
#include "physics/simulation.h"
#include "plan/body_position.h"
#include "support/box_mesh.h"

namespace papilio::clip {
namespace {

constexpr double kGroundM = -0.75;  // the scene's, where the garden stands
constexpr double kFenceZM = 6.8, kGapHalfM = 0.18, kPostM = 0.02;

struct Box {
  glm::dvec3 lo, hi;
};

// The fence's posts and rails (garden_model.cpp), lifted onto the scene's ground.
std::vector<Box> fence() {
  std::vector<Box> boxes;
  const glm::dvec3 up(0, kGroundM, 0);
  for (double x : {-1.5, -1.0, -0.5, -kGapHalfM, kGapHalfM, 0.5, 1.0, 1.5})
    boxes.push_back({up + glm::dvec3(x - kPostM, 0, kFenceZM - kPostM),
                     up + glm::dvec3(x + kPostM, 0.5, kFenceZM + kPostM)});
  for (double y : {0.18, 0.40}) {
    boxes.push_back({up + glm::dvec3(-1.5, y - 0.025, kFenceZM - 0.01),
                     up + glm::dvec3(-kGapHalfM, y + 0.025, kFenceZM + 0.01)});
    boxes.push_back({up + glm::dvec3(kGapHalfM, y - 0.025, kFenceZM - 0.01),
                     up + glm::dvec3(1.5, y + 0.025, kFenceZM + 0.01)});
  }
  return boxes;
}

TEST(GardenScene, TheFlightThreadsTheFenceGapAndKeepsClearOnEveryStep) {
  const io::SceneConfig scene =
      io::load_scene(std::filesystem::path(PAPILIO_SOURCE_DIR) / "docs/scenes/garden.toml", {});
  const PlannedFlight planned = plan_scene_flight(scene, nullptr, true);
  EXPECT_NEAR(planned.reach_m, 0.0577, 0.001);  // the bundled butterfly's
  EXPECT_GT(planned.route.legs_routed, 0);
  const physics::FlightModel flight =
      physics::make_flight_model(planned.flight, planned.plan.schedule);
  EXPECT_GT(flight.params.simulation.duration_s, 18.0);
  EXPECT_LT(flight.params.simulation.duration_s, 24.0);
  const std::vector<Box> boxes = fence();
  double closest_m = 1e9;
  std::vector<glm::dvec3> steps;
  physics::run_flight(flight, [&](std::int64_t, double, const physics::State& x) {
    const glm::dvec3 p = plan::body_position_m(x);
    steps.push_back(p);
    double d = p.y - kGroundM;
    for (const Box& b : boxes) d = std::min(d, test::box_distance(p, b.lo, b.hi));
    closest_m = std::min(closest_m, d - planned.reach_m);
  });
  std::printf("closest approach of the extent to the fence or ground: %.4f m\n", closest_m);
  EXPECT_GE(closest_m, 0.01 - 1e-4);
  // The first crossing of the fence's line: inside the gap, with room for the wings.
  bool crossed = false;
  for (std::size_t i = 1; i < steps.size() && !crossed; ++i)
    if (steps[i - 1].z < kFenceZM && steps[i].z >= kFenceZM) {
      crossed = true;
      const double rail_top = kGroundM + 0.425;
      std::printf("crosses the fence at x %.3f m, y %.3f m\n", steps[i].x, steps[i].y);
      EXPECT_LT(std::fabs(steps[i].x), kGapHalfM - kPostM);
      EXPECT_LT(steps[i].y, rail_top);  // below the top rail: through the gap, not over
    }
  EXPECT_TRUE(crossed);
}

}  // namespace
}  // namespace papilio::clip
