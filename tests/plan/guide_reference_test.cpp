// A guide (timed keys, as a DCC tool exports a curve) is followed by the model's
// own flight, measured on the replay; a guide beyond the model is refused.
#include "plan/guide_reference.h"

#include <cmath>

#include <gtest/gtest.h>

#include "physics/simulation.h"
#include "plan/plan_report.h"
#include "plan/planner.h"
#include "support/input_error_of.h"
#include "test_paths.h"

namespace papilio::plan {
namespace {

// A flight keyed at 30 fps, as `papilio export` keys the body: a climb into a
// left turn of radius 3 m, planned from waypoints.
std::vector<GuideKey> keys_of_a_planned_turn() {
  PathSpec path = test_paths::quarter_turn(0.5, 5);
  path.waypoints.erase(path.waypoints.end() - 2);  // out of the turn on a bend
  const Plan plan = plan_flight(physics::paper_defaults(), path);
  const auto replay = physics::make_flight_model(physics::paper_defaults(), plan.schedule);
  std::vector<GuideKey> keys;
  for (const auto& s : physics::record_flight(replay, 400))  // every 1/30 s
    keys.push_back({s.t_s, {s.state.x_m, s.state.y_m, s.state.z_m}});
  return keys;
}

TEST(GuideReference, AFlightKeyedAt30FpsIsFollowedAtItsTimes) {
  PathSpec guide;
  guide.guide = keys_of_a_planned_turn();
  const Plan plan = plan_flight(physics::paper_defaults(), guide);
  const auto replay = physics::make_flight_model(physics::paper_defaults(), plan.schedule);
  const PlanReport report = evaluate_plan(replay, guide, plan.reference);
  EXPECT_LT(report.mean_deviation_m, 0.10);  // the bound for 3D paths
  // The keys are timed: at every time, within the 5 cm of a waypoint's time_s.
  EXPECT_LT(report.max_time_error_m, 0.05);
  EXPECT_GT(report.max_bank_deg, 5.0);  // it banks into the turn
}

TEST(GuideReference, TheBeatAverageTakesOutTheKeyedSwingOnly) {
  // The reference is the guide averaged over a wing beat: for a guide moving at
  // a constant velocity it is the guide itself.
  PathSpec guide;
  for (int k = 0; k <= 60; ++k) guide.guide.push_back({k / 30.0, {0, 0, 1.5 * k / 30.0}});
  const FlightLimits limits = flight_limits(physics::make_flight_model(physics::paper_defaults()));
  const ReferencePath r = build_guide_reference(guide, glm::dvec3(0.0), limits);
  for (double t = 0.1; t < 1.9; t += 0.1) EXPECT_NEAR(r.position_at(t).z, 1.5 * t, 1e-9) << t;
  EXPECT_NEAR(r.velocity_at(1.0).z, 1.5, 1e-9);
  EXPECT_DOUBLE_EQ(r.end_s, 2.0);
}

TEST(GuideReference, RefusesAGuideTheModelCannotFlyNamingTheTimeAndLimit) {
  const FlightLimits limits = flight_limits(physics::make_flight_model(physics::paper_defaults()));
  const auto message = [&](std::vector<GuideKey> keys) {
    PathSpec path;
    path.source = "guide.csv";
    path.guide = std::move(keys);
    return testing::input_error_of([&] { build_guide_reference(path, glm::dvec3(0.0), limits); });
  };
  std::vector<GuideKey> fast;
  for (int k = 0; k <= 30; ++k) fast.push_back({k / 30.0, {0, 0, 6.0 * k / 30.0}});
  EXPECT_NE(message(fast).find("guide.csv: at t = "), std::string::npos) << message(fast);
  EXPECT_NE(message(fast).find("above the model's largest forward speed, 4.38 m/s"),
            std::string::npos)
      << message(fast);
  EXPECT_NE(message({{0, {0, 0, 0}}, {0.5, {0, 0, 1}}, {0.5, {0, 0, 2}}})
                .find("key 3 (t = 0.5 s) is not after key 2 (t = 0.5 s)"),
            std::string::npos);
  EXPECT_NE(message({{0, {0, 0, 0}}, {1e-300, {0, 0, 1e-3}}})
                .find("times must increase, by at least 1 µs"),
            std::string::npos);
  EXPECT_NE(message({{0, {1, 0, 0}}, {1, {1, 0, 1}}})
                .find("the guide starts at [1, 0, 0] but the flight starts at [0, 0, 0]"),
            std::string::npos);
  EXPECT_NE(message({{0, {0, 0, 0}}}).find("at least two keys"), std::string::npos);
}

}  // namespace
}  // namespace papilio::plan
