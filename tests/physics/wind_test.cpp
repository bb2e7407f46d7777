// Moving air (MODEL.md §8 "Wind", physics/wind.h): still air is the paper's
// flight bit for bit; in a constant wind the flight relative to the air
// settles to the still-air flight, so over 10-20 s the ground velocity is
// the still-air one plus the wind; gusts and series are what they say; the
// turbulence is divergence-free, at its intensity, the same for a seed.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "physics/simulation.h"
#include "physics/wind.h"

namespace papilio::physics {
namespace {

struct MeanVelocity {
  double x = 0, y = 0, z = 0;
};

// Mean ground velocity over [10, 20] s: displacement over time.
MeanVelocity mean_velocity_10_to_20(const FlightModel& m) {
  State at_10{};
  const State end = run_flight(m, [&](std::int64_t i, double, const State& x) {
    if (i == 120000) at_10 = x;
  });
  return {(end.x_m - at_10.x_m) / 10.0, (end.y_m - at_10.y_m) / 10.0, (end.z_m - at_10.z_m) / 10.0};
}

TEST(Wind, StillAirIsThePapersFlightBitForBit) {
  FlightParams p = paper_defaults();
  const FlightSummary still = summarize_flight(make_flight_model(p));
  // A wind field of zeros everywhere is still air, and skipped as such.
  p.air.wind.constant = {0.0, 0.0, 0.0};
  const FlightModel m = make_flight_model(p);
  EXPECT_FALSE(m.moving_air);
  const FlightSummary again = summarize_flight(m);
  EXPECT_EQ(still.final_state.y_m, again.final_state.y_m);
  EXPECT_EQ(still.final_state.z_m, again.final_state.z_m);
}

TEST(Wind, InAConstantWindTheAirRelativeFlightIsTheStillAirOne) {
  const MeanVelocity still = mean_velocity_10_to_20(make_flight_model(paper_defaults()));
  // A headwind with an updraft, and a crosswind (which turns the heading into
  // the air's motion: the airspeed is then the still-air one in another direction).
  for (const AirVelocity wind : {AirVelocity{0.0, 0.3, -1.0}, AirVelocity{0.0, -0.2, 1.5}}) {
    FlightParams p = paper_defaults();
    p.air.wind.constant = wind;
    const FlightModel m = make_flight_model(p);
    ASSERT_TRUE(m.moving_air);
    const MeanVelocity v = mean_velocity_10_to_20(m);
    SCOPED_TRACE("wind (" + std::to_string(wind.x_m_s) + ", " + std::to_string(wind.y_m_s) + ", " +
                 std::to_string(wind.z_m_s) + ")");
    // The still-air flight's own spread: 339-340 cm/s forward, level within 1 cm/s.
    EXPECT_NEAR(v.z, still.z + wind.z_m_s, 0.01);
    EXPECT_NEAR(v.y, still.y + wind.y_m_s, 0.01);
    EXPECT_NEAR(v.x, 0.0, 1e-9);
  }
  FlightParams p = paper_defaults();
  p.air.wind.constant = {0.8, 0.0, 0.0};
  const MeanVelocity v = mean_velocity_10_to_20(make_flight_model(p));
  const double airspeed = std::hypot(v.x - 0.8, v.z);
  EXPECT_NEAR(airspeed, std::hypot(still.x, still.z), 0.01);
  EXPECT_NEAR(v.y, still.y, 0.01);
}

TEST(Wind, GustsAndSeriesAreTheirShapes) {
  WindField w;
  w.constant = {0.1, 0.0, 0.0};
  w.series = {{1.0, {0.0, 0.0, 1.0}}, {3.0, {0.0, 0.0, 3.0}}};
  w.gusts = {{5.0, 2.0, {0.0, 2.0, 0.0}}};
  auto at = [&w](double t) { return wind_at(w, 0.0, 0.0, 0.0, t); };
  EXPECT_DOUBLE_EQ(at(0.0).z_m_s, 1.0);    // held before the first key
  EXPECT_DOUBLE_EQ(at(2.0).z_m_s, 2.0);    // linear between keys
  EXPECT_DOUBLE_EQ(at(10.0).z_m_s, 3.0);   // held after the last
  EXPECT_DOUBLE_EQ(at(2.0).x_m_s, 0.1);    // plus the constant
  EXPECT_DOUBLE_EQ(at(5.0).y_m_s, 0.0);    // the 1 - cos gust: 0 at its ends,
  EXPECT_DOUBLE_EQ(at(6.0).y_m_s, 2.0);    // its peak at the middle,
  EXPECT_NEAR(at(5.5).y_m_s, 1.0, 1e-12);  // half at a quarter
  EXPECT_DOUBLE_EQ(at(7.0).y_m_s, 0.0);
}

TEST(Wind, TurbulenceIsDivergenceFreeAtItsIntensityAndSeeded) {
  const TurbulenceParams p{0.5, 0.3, 42};
  WindField w;
  w.turbulence = make_turbulence(p);
  ASSERT_EQ(w.turbulence.size(), static_cast<std::size_t>(kTurbulenceModes));
  // Divergence by central differences at scattered points: zero to the
  // differencing error, against velocity gradients of order intensity / scale.
  const double d = 1e-5;
  double worst_divergence = 0, worst_gradient = 0;
  double sum_sq[3] = {0, 0, 0};
  int n = 0;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 5; ++k) {
        const double x = 0.37 * i, y = 0.29 * j, z = 0.41 * k, t = 0.13 * (i + j);
        const double dux = wind_at(w, x + d, y, z, t).x_m_s - wind_at(w, x - d, y, z, t).x_m_s;
        const double dvy = wind_at(w, x, y + d, z, t).y_m_s - wind_at(w, x, y - d, z, t).y_m_s;
        const double dwz = wind_at(w, x, y, z + d, t).z_m_s - wind_at(w, x, y, z - d, t).z_m_s;
        worst_divergence = std::max(worst_divergence, std::abs(dux + dvy + dwz) / (2 * d));
        worst_gradient = std::max(worst_gradient, std::abs(dux) / (2 * d));
        const AirVelocity u = wind_at(w, x, y, z, t);
        sum_sq[0] += u.x_m_s * u.x_m_s;
        sum_sq[1] += u.y_m_s * u.y_m_s;
        sum_sq[2] += u.z_m_s * u.z_m_s;
        ++n;
      }
  EXPECT_GT(worst_gradient, 0.5);  // it varies: ~ intensity / scale = 1.7 /s
  EXPECT_LT(worst_divergence, 1e-6);
  // RMS per component near the intensity (2000 points of a 32-mode field).
  for (double s : sum_sq) EXPECT_NEAR(std::sqrt(s / n), 0.5, 0.15);
  // The same seed gives the same field; another seed another.
  const std::vector<TurbulenceMode> again = make_turbulence(p);
  EXPECT_EQ(again.front().kx, w.turbulence.front().kx);
  EXPECT_EQ(again.back().phase_rad, w.turbulence.back().phase_rad);
  EXPECT_NE(make_turbulence({0.5, 0.3, 43}).front().kx, w.turbulence.front().kx);
  EXPECT_TRUE(make_turbulence({0.0, 0.3, 42}).empty());
}

TEST(Wind, TurbulenceShakesTheFlightWithoutDrivingItOff) {
  FlightParams p = paper_defaults();
  p.air.wind.turbulence = make_turbulence({0.3, 0.5, 7});
  const FlightModel m = make_flight_model(p);
  const MeanVelocity still = mean_velocity_10_to_20(make_flight_model(paper_defaults()));
  const MeanVelocity v = mean_velocity_10_to_20(m);
  // The air has no mean motion: unsteered, the flight keeps about its ground
  // speed, but the eddies turn its heading (weathervaning into the moving
  // air), so it leaves the plane and wanders off its line.
  const double speed = std::hypot(v.x, v.z);
  std::printf(
      "turbulence 0.3 m/s: mean ground velocity (%.3f, %.3f, %.3f) m/s, still air "
      "(%.3f, %.3f, %.3f)\n",
      v.x, v.y, v.z, still.x, still.y, still.z);
  EXPECT_NEAR(speed, std::hypot(still.x, still.z), 0.35);
  EXPECT_GT(std::abs(v.x), 0.01);
}

}  // namespace
}  // namespace papilio::physics
