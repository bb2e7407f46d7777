// Routing round the set, measured from the flown trajectory: every RK4
// step's body centre against boxes and a ground plane whose distances are
// worked out here, not by the library under test.
#include "plan/route.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "physics/params.h"
#include "physics/simulation.h"
#include "plan/body_position.h"
#include "plan/plan_report.h"
#include "plan/planner.h"
#include "support/box_mesh.h"
#include "test_paths.h"

namespace papilio::plan {
namespace {

using test_paths::at;

constexpr double kReachM = 0.0577;  // the bundled butterfly's (clip::butterfly_reach_m)
constexpr double kClearanceM = 0.01;
constexpr double kGroundM = -1.0;

struct Box {
  std::string name;
  glm::dvec3 lo, hi;
  double distance(const glm::dvec3& p) const { return test::box_distance(p, lo, hi); }
};

world::SolidMesh mesh_of(const Box& b) { return test::box_mesh(b.name, b.lo, b.hi); }

struct Flown {
  RoutedPath route;
  std::vector<glm::dvec3> steps;  // every RK4 step's body centre
  PlanReport report;
  double closest_gap_m = 1e9;  // the extent's least distance to any box or the ground
};

Flown fly_round(const std::vector<Box>& boxes, PathSpec path) {
  std::vector<world::SolidMesh> meshes;
  for (const Box& b : boxes) meshes.push_back(mesh_of(b));
  const world::SolidWorld w(meshes, kGroundM);
  const Clearance clear{&w, kReachM, kClearanceM};
  Flown f;
  const physics::FlightParams params = physics::paper_defaults();
  const RoutedPlan routed = plan_clear_of_world(params, path, clear, {});
  EXPECT_FALSE(routed.contact);
  f.route = routed.route;
  const Plan& plan = routed.plan;
  const physics::FlightModel flight = physics::make_flight_model(params, plan.schedule);
  physics::run_flight(flight, [&](std::int64_t, double, const physics::State& x) {
    const glm::dvec3 p = body_position_m(x);
    f.steps.push_back(p);
    double d = p.y - kGroundM;
    for (const Box& b : boxes) d = std::min(d, b.distance(p));
    f.closest_gap_m = std::min(f.closest_gap_m, d - kReachM);
  });
  f.report = evaluate_plan(flight, f.route.path, plan.reference);
  return f;
}

// The user's waypoints (not the routed points) within 5 cm.
void expect_waypoints_met(const Flown& f) {
  for (std::size_t k = 0; k < f.report.waypoints.size(); ++k) {
    if (f.route.path.waypoints[k].routed) continue;
    EXPECT_LT(f.report.waypoints[k].miss_m, 0.05) << k;
  }
}

// Where the flight crosses z = z_m (linear between steps).
glm::dvec3 crossing(const Flown& f, double z_m) {
  for (std::size_t i = 1; i < f.steps.size(); ++i)
    if (f.steps[i - 1].z < z_m && f.steps[i].z >= z_m) {
      const double u = (z_m - f.steps[i - 1].z) / (f.steps[i].z - f.steps[i - 1].z);
      return f.steps[i - 1] + (f.steps[i] - f.steps[i - 1]) * u;
    }
  ADD_FAILURE() << "never crosses z = " << z_m;
  return glm::dvec3(0.0);
}

PathSpec straight_to(double x, double y, double z) {
  PathSpec p;
  p.source = "test [path]";
  p.waypoints = {at(x, y, z)};
  return p;
}

TEST(Route, AWallAcrossAStraightPathIsFlownOverOrRoundEveryStepClear) {
  // 2 m wide, 1.5 m tall, standing on the ground across the 6 m path.
  const Box wall{"wall", {-1.0, kGroundM, 2.9}, {1.0, kGroundM + 1.5, 3.1}};
  const Flown f = fly_round({wall}, straight_to(0, 0, 6));
  EXPECT_EQ(f.route.legs_routed, 1);
  EXPECT_GT(f.route.route_length_m, f.route.straight_length_m);
  EXPECT_GE(f.closest_gap_m, kClearanceM);  // on every step
  expect_waypoints_met(f);
  const glm::dvec3 at_wall = crossing(f, 3.0);
  EXPECT_TRUE(at_wall.y > wall.hi.y || std::abs(at_wall.x) > 1.0) << at_wall.x << " " << at_wall.y;
}

TEST(Route, AThirtyCentimetreGapInAFenceIsThreaded) {
  // A fence 6 m wide and 3 m tall with a 30 cm gap, the path aimed past it:
  // round or over is more than 2 m off, beyond the search, so it must thread.
  // The gap's centre on the search grid's line, and off it by half a cell.
  for (const double shift_m : {0.0, 0.02, -0.013}) {
    const std::vector<Box> fence = {
        {"fence_left", {0.15 + shift_m, kGroundM, 3.0}, {3.0, 2.0, 3.1}},
        {"fence_right", {-3.0, kGroundM, 3.0}, {-0.15 + shift_m, 2.0, 3.1}}};
    const Flown f = fly_round(fence, straight_to(0.5, 0, 6));
    EXPECT_EQ(f.route.legs_routed, 1) << shift_m;
    EXPECT_GE(f.closest_gap_m, kClearanceM) << shift_m;
    expect_waypoints_met(f);
    const glm::dvec3 in_gap = crossing(f, 3.05);
    EXPECT_LT(std::abs(in_gap.x - shift_m), 0.15 - kReachM) << shift_m << " " << in_gap.x;
  }
}

TEST(Route, AWaypointNearerASurfaceThanTheMarginIsStillFlown) {
  // 9 cm over the ground: clear of it by the reach and the clearance (6.8 cm),
  // inside the 3 cm margin the route keeps elsewhere.
  PathSpec path = straight_to(0, kGroundM + 0.09, 4);
  path.waypoints[0].hover_s = 1.0;
  const Flown f = fly_round({}, path);
  EXPECT_EQ(f.route.legs_routed, 0);
  EXPECT_GE(f.closest_gap_m, kClearanceM);
  expect_waypoints_met(f);
}

TEST(Route, ASlalomRoundThreeBoardsFromAlternateSides) {
  // Boards 1.6 m wide from the left, the right, the left: the straight path
  // meets each; the route weaves round their free ends.
  const std::vector<Box> boards = {{"board_1", {-0.1, kGroundM, 2.0}, {1.5, 2.0, 2.05}},
                                   {"board_2", {-1.5, kGroundM, 4.0}, {0.1, 2.0, 4.05}},
                                   {"board_3", {-0.1, kGroundM, 6.0}, {1.5, 2.0, 6.05}}};
  const Flown f = fly_round(boards, straight_to(0, 0, 8));
  EXPECT_GE(f.closest_gap_m, kClearanceM);
  expect_waypoints_met(f);
  EXPECT_LT(crossing(f, 2.02).x, -0.1);  // right of board 1 (x is to the left)
  EXPECT_GT(crossing(f, 4.02).x, 0.1);   // left of board 2
  EXPECT_LT(crossing(f, 6.02).x, -0.1);  // right of board 3
}

TEST(Route, AClearPathIsLeftAsItIs) {
  const Box far{"far", {5.0, kGroundM, 0.0}, {6.0, 0.0, 1.0}};
  const Flown f = fly_round({far}, straight_to(0, 0, 6));
  EXPECT_EQ(f.route.legs_routed, 0);
  EXPECT_EQ(f.route.path.waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(f.route.route_length_m, f.route.straight_length_m);
}

TEST(Route, NoRouteIsRefusedNamingTheLegAndWhatBlocksIt) {
  // A wall far wider and taller than the search reaches round.
  const Box wall{"cliff", {-20.0, kGroundM, 2.9}, {20.0, 20.0, 3.1}};
  const world::SolidWorld w({mesh_of(wall)}, kGroundM);
  try {
    route_path(straight_to(0, 0, 6), glm::dvec3(0.0), {&w, kReachM, kClearanceM}, 0.03);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* part : {"leg from the start to waypoint 1", "blocked by 'cliff'"})
      EXPECT_NE(m.find(part), std::string::npos) << part << "\n" << m;
  }
}

}  // namespace
}  // namespace papilio::plan
