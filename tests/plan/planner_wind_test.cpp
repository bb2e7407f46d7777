// The planner in moving air (MODEL.md §8 "Wind"): it plans with the model's
// own air, so it corrects for wind and turbulence as the flight meets them.
// Tolerances are twice the still-air ones (planner_test.cpp).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "physics/simulation.h"
#include "plan/plan_report.h"
#include "plan/planner.h"
#include "support/input_error_of.h"
#include "test_paths.h"

namespace papilio::plan {
namespace {

using test_paths::at;
using test_paths::quarter_turn;

constexpr double kPassM = 2 * 0.05;  // twice the still-air 5 cm

PlanReport fly_in(const physics::WindField& wind, const PathSpec& path) {
  physics::FlightParams p = physics::paper_defaults();
  p.air.wind = wind;
  const Plan plan = plan_flight(p, path);
  return evaluate_plan(physics::make_flight_model(p, plan.schedule), path, plan.reference);
}

void print(const char* what, const PlanReport& r) {
  double worst = 0;
  for (const WaypointResult& w : r.waypoints) worst = std::max(worst, w.miss_m);
  std::printf("%s: worst waypoint miss %.3f m, path deviation mean %.3f max %.3f m\n", what, worst,
              r.mean_deviation_m, r.max_deviation_m);
}

TEST(PlannerWind, ClimbsAgainstAHeadwindWithAnUpdraft) {
  PathSpec path;
  path.waypoints = {at(0, 1, 6), at(0, 1, 12)};
  physics::WindField wind;
  wind.constant = {0.0, 0.2, -0.8};
  const PlanReport r = fly_in(wind, path);
  print("headwind 0.8 m/s, updraft 0.2 m/s", r);
  for (const WaypointResult& w : r.waypoints) EXPECT_LT(w.miss_m, kPassM);
  EXPECT_LT(r.rms_deviation_m, 2 * 0.05);
}

// A path in the y-z plane is flown unbanked in still air; a crosswind blows
// the flight out of the plane, so there the bank steers it back.
TEST(PlannerWind, HoldsAPlanarPathInACrosswind) {
  PathSpec path;
  path.waypoints = {at(0, 1, 6), at(0, 1, 12)};
  physics::WindField wind;
  wind.constant = {0.4, 0.0, 0.0};
  const PlanReport r = fly_in(wind, path);
  print("planar path, crosswind 0.4 m/s", r);
  for (const WaypointResult& w : r.waypoints) EXPECT_LT(w.miss_m, kPassM);
  EXPECT_GT(r.max_bank_deg, 1.0) << "it banks to hold the plane";
  EXPECT_LT(r.mean_deviation_m, 2 * 0.10);
}

TEST(PlannerWind, TurnsInACrosswindWithTurbulence) {
  physics::WindField wind;
  wind.constant = {0.5, 0.0, 0.0};
  wind.turbulence_params = {0.15, 0.5, 3};
  wind.turbulence = physics::make_turbulence(wind.turbulence_params);
  const PathSpec path = quarter_turn();
  const PlanReport r = fly_in(wind, path);
  print("crosswind 0.5 m/s, turbulence 0.15 m/s", r);
  for (const WaypointResult& w : r.waypoints) EXPECT_LT(w.miss_m, kPassM);
  EXPECT_LT(r.mean_deviation_m, 2 * 0.10);  // twice the bound for 3D paths
  // The largest is the start: at rest on the ground, it is 0.5 m/s through
  // the air sideways, and drifts 10-13 cm before its forward speed lets the
  // bank turn it (in still air the turn's largest is 2.5 cm).
  EXPECT_LT(r.max_deviation_m, 0.15);
}

TEST(PlannerWind, RefusesAWindTheModelCannotFlyAgainstNamingTimeWindAndLimit) {
  PathSpec path;
  path.waypoints = {at(0, 0, 6), at(0, 0, 12)};
  physics::WindField headwind;
  headwind.gusts = {{1.0, 1.0, {0.0, 0.0, -3.0}}};  // a 3 m/s gust head-on
  const std::string too_fast = testing::input_error_of([&] { fly_in(headwind, path); });
  EXPECT_NE(too_fast.find("[path]: at t = "), std::string::npos) << too_fast;
  EXPECT_NE(too_fast.find("the model flies at most 4.38 m/s (MODEL.md §5)"), std::string::npos)
      << too_fast;
  physics::WindField downdraft;
  downdraft.constant = {0.0, -12.0, 0.0};  // beyond its ~10 m/s best climb
  const std::string sinking = testing::input_error_of([&] { fly_in(downdraft, path); });
  EXPECT_NE(sinking.find("the wind [0, -12, 0] m/s asks for a climb of"), std::string::npos)
      << sinking;
  // A gentle wind is flown, not refused.
  physics::WindField gentle;
  gentle.constant = {0.0, 0.0, -0.5};
  EXPECT_LT(fly_in(gentle, path).waypoints[1].miss_m, kPassM);
}

}  // namespace
}  // namespace papilio::plan
