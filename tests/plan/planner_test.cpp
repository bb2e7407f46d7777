// The planner flies the planar paths and a 3D turn; every figure is
// measured on the replay of the schedule it wrote (the flight a render shows).
#include "plan/planner.h"

#include <cmath>

#include <gtest/gtest.h>

#include "physics/simulation.h"
#include "plan/plan_report.h"
#include "support/input_error_of.h"
#include "test_paths.h"

namespace papilio::plan {
namespace {

struct Flown {
  Plan plan;
  PlanReport report;
  std::vector<physics::TrajectorySample> samples;  // every 1 ms
};

Flown fly(const PathSpec& path) {
  Flown f;
  f.plan = plan_flight(physics::paper_defaults(), path);
  const physics::FlightModel replay =
      physics::make_flight_model(physics::paper_defaults(), f.plan.schedule);
  f.report = evaluate_plan(replay, path, f.plan.reference);
  f.samples = physics::record_flight(replay, 12);
  return f;
}

using test_paths::at;
using test_paths::kPi;
using test_paths::quarter_turn;

// The tolerance for passing a waypoint: 5 cm at closest approach.
constexpr double kPassM = 0.05;
// Over a hover, the beat-averaged body centre: 1 cm.
constexpr double kHoverM = 0.01;

TEST(Planner, ClimbsOneMetreOverSixThenFliesLevel) {
  PathSpec path;
  path.waypoints = {at(0, 1, 6), at(0, 1, 12)};
  const Flown f = fly(path);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_LT(f.report.waypoints[k].miss_m, kPassM) << k;
  EXPECT_EQ(f.report.max_bank_deg, 0.0);  // a planar path is flown without bank
  for (const auto& s : f.samples) ASSERT_EQ(s.state.x_m, 0.0);
  EXPECT_LT(f.report.rms_deviation_m, 0.05);
}

TEST(Planner, DescendsToAPointAndHoversThereForTwoSeconds) {
  PathSpec path;
  path.waypoints = {at(0, -0.5, 3, 2.0), at(0, -0.5, 6, 1.0)};
  const Flown f = fly(path);
  EXPECT_LT(f.report.waypoints[0].miss_m, kPassM);
  EXPECT_GE(f.report.waypoints[0].hover_max_deviation_m, 0.0);
  EXPECT_LT(f.report.waypoints[0].hover_max_deviation_m, kHoverM);
  // The hover is the model's own: the body still swings within each beat (cm).
  const double from = f.plan.reference.arrival_s[0] + 0.5, to = f.plan.reference.departure_s[0];
  double z_min = 1e9, z_max = -1e9;
  for (const auto& s : f.samples)
    if (s.t_s >= from && s.t_s <= to) {
      z_min = std::min(z_min, s.state.z_m);
      z_max = std::max(z_max, s.state.z_m);
    }
  EXPECT_GT(z_max - z_min, 0.02);
  EXPECT_LT(z_max - z_min, 0.12);
}

TEST(Planner, LandsAtRestOnTheLastWaypoint) {
  PathSpec path;
  path.waypoints = {at(0, 0.3, 4), at(0, 0.2, 7, 1.5)};
  const Flown f = fly(path);
  EXPECT_LT(f.report.waypoints[1].miss_m, kPassM);
  EXPECT_LT(f.report.waypoints[1].hover_max_deviation_m, kHoverM);
  // At the end: the last beat's mean velocity is (nearly) zero, at the spot.
  const auto& s = f.samples;
  const std::size_t beat = 100;  // samples per stroke period (1 ms each)
  const auto& a = s[s.size() - 1 - beat].state;
  const auto& b = s.back().state;
  const double mean_speed = std::hypot(b.y_m - a.y_m, b.z_m - a.z_m) / 0.1;
  EXPECT_LT(mean_speed, 0.03);
}

TEST(Planner, ReachesATimedWaypointAtItsTime) {
  PathSpec path;
  Waypoint w = at(0, 0.5, 4);
  w.time_s = 3.0;
  path.waypoints = {w, at(0, 0.5, 8)};
  const Flown f = fly(path);
  EXPECT_DOUBLE_EQ(f.report.waypoints[0].reached_s, 3.0);
  EXPECT_LT(f.report.waypoints[0].miss_m, kPassM);
}

TEST(Planner, TurnsNinetyDegreesOnAThreeMetreRadius) {
  const PathSpec path = quarter_turn();
  const Flown f = fly(path);
  for (std::size_t k = 0; k < path.waypoints.size(); ++k)
    EXPECT_LT(f.report.waypoints[k].miss_m, kPassM) << k;
  EXPECT_LT(f.report.mean_deviation_m, 0.10);  // the bound for 3D paths
  EXPECT_LT(f.report.max_deviation_m, 0.05);
  const auto& end = f.samples.back().state;
  EXPECT_NEAR(end.heading_rad, kPi / 2, 0.1);  // now flying along +x
}

TEST(Planner, BanksAsACoordinatedTurnInASteadyTurn) {
  // Over the middle of the quarter circle (the 15° to the 75° waypoint): the mean
  // bank against tan β = v² / (g R), v the beat-averaged speed along the arc.
  const PathSpec path = quarter_turn();
  const Flown f = fly(path);
  const double from = f.plan.reference.arrival_s[1], to = f.plan.reference.arrival_s[5];
  double bank_sum = 0, span = 0;
  for (std::size_t k = 0; k < f.plan.schedule.half_strokes.size(); ++k) {
    const auto& stroke = physics::paper_defaults().stroke;
    const double a = physics::half_stroke_start_s(stroke, static_cast<std::int64_t>(k));
    const double b = physics::half_stroke_end_s(stroke, static_cast<std::int64_t>(k));
    if (a < from || b > to) continue;
    bank_sum += f.plan.schedule.half_strokes[k].bank_deg * (b - a);
    span += b - a;
  }
  ASSERT_GT(span, 1.0);
  const double bank_rad = bank_sum / span * kPi / 180;
  const auto mean = beat_averaged_positions(f.samples, 0.1);
  double arc = 0;
  for (std::size_t i = 1; i < f.samples.size(); ++i)
    if (f.samples[i].t_s > from && f.samples[i].t_s <= to)
      arc += glm::length(mean[i] - mean[i - 1]);
  const double v = arc / (to - from);
  EXPECT_GT(v, 1.5);  // at cruise, not crawling round
  const double coordinated = v * v / (physics::paper_defaults().air.gravity_m_s2 * 3.0);
  EXPECT_NEAR(std::tan(bank_rad), coordinated, 0.15 * coordinated)
      << "mean bank " << bank_rad * 180 / kPi << "° at " << v << " m/s";
}

TEST(Planner, FliesAFigureOfEightThroughFourWaypoints) {
  // Lobes 4 m long either side of a crossing at (0, 0, 6): out left, back through
  // the crossing, round the right lobe and through the crossing to the first point.
  PathSpec path;
  path.waypoints = {at(2.83, 0, 8), at(2.83, 0, 4), at(-2.83, 0, 8), at(-2.83, 0, 4),
                    at(2.83, 0, 8)};
  const Flown f = fly(path);
  EXPECT_LT(f.report.mean_deviation_m, 0.10);  // the bound
  EXPECT_LT(f.report.max_deviation_m, 0.15);
  for (std::size_t k = 0; k < path.waypoints.size(); ++k)
    EXPECT_LT(f.report.waypoints[k].miss_m, 2 * kPassM) << k;
  // It turns both ways, banked into each lobe.
  double most_left = 0, most_right = 0;
  for (const auto& h : f.plan.schedule.half_strokes) {
    most_left = std::max(most_left, h.bank_deg);
    most_right = std::min(most_right, h.bank_deg);
  }
  EXPECT_GT(most_left, 10.0);
  EXPECT_LT(most_right, -10.0);
}

TEST(Planner, RefusesWhatTheModelCannotFlyNamingTheWaypointAndLimit) {
  const auto message = [](std::vector<Waypoint> w) {
    PathSpec path;
    path.waypoints = std::move(w);
    return testing::input_error_of([&] { plan_flight(physics::paper_defaults(), path); });
  };
  Waypoint fast = at(0, 0, 4);
  fast.speed_m_s = 6.0;
  EXPECT_NE(message({fast}).find("waypoint 1 (position_m = [0, 0, 4]): speed_m_s = 6 is above "
                                 "the model's largest forward speed, 4.38 m/s"),
            std::string::npos)
      << message({fast});
  Waypoint soon = at(0, 0, 40);
  soon.time_s = 2.0;
  EXPECT_NE(message({soon}).find("waypoint 1 (position_m = [0, 0, 40]): time_s = 2 is too soon"),
            std::string::npos);
  Waypoint steep = at(0, 30, 1);
  steep.time_s = 2.0;
  EXPECT_NE(message({steep}).find("above the model's largest climb rate"), std::string::npos);
  Waypoint sharp = at(0.3, 0, 4.3);
  sharp.speed_m_s = 4.0;
  EXPECT_NE(message({at(0, 0, 4), sharp, at(0.6, 0, 4)})
                .find("waypoint 2 (position_m = [0.3, 0, 4.3]): the path turns with radius"),
            std::string::npos);
}

TEST(FlightLimits, ComeFromTheModel) {
  const physics::FlightModel m = physics::make_flight_model(physics::paper_defaults());
  const FlightLimits l = flight_limits(m);
  EXPECT_NEAR(l.max_speed_m_s, 4.38, 0.01);  // MODEL.md §7
  // Hover: lift beyond the weight, so the model can climb; a heavier butterfly climbs slower.
  EXPECT_GT(l.hover.max_climb_m_s, 1.0);
  physics::FlightParams heavy = physics::paper_defaults();
  heavy.butterfly.mass_kg *= 3;
  EXPECT_LT(flight_limits(physics::make_flight_model(heavy)).hover.max_climb_m_s,
            l.hover.max_climb_m_s);
  // The hover pair 90° ± δ of PLANNING-NOTES.md carries the weight at δ near 9.6°.
  const double weight = m.params.butterfly.mass_kg * m.params.air.gravity_m_s2;
  const MeanWingForce f =
      mean_wing_force(m, 0, physics::deg_to_rad(99.6), physics::deg_to_rad(80.4));
  EXPECT_NEAR(f.up_n / weight, 1.0, 0.1);
  EXPECT_NEAR(f.forward_n / weight, 0.0, 1e-9);
}

}  // namespace
}  // namespace papilio::plan
