// A stroke table (the stroke's sines and cosines computed once for many runs)
// leaves every step of a flight as it was, to the bit, and is ignored where it
// does not fit.
#include "physics/stroke_table.h"

#include <gtest/gtest.h>

#include <vector>

#include "physics/simulation.h"

namespace papilio::physics {
namespace {

std::vector<State> every_step(const FlightModel& m, const State& start = {}) {
  std::vector<State> out;
  run_flight(
      m, [&](std::int64_t, double, const State& x) { out.push_back(x); }, start);
  return out;
}

void expect_same_bits(const std::vector<State>& a, const std::vector<State>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].y_m, b[i].y_m) << "step " << i;
    ASSERT_EQ(a[i].z_m, b[i].z_m) << "step " << i;
    ASSERT_EQ(a[i].vy_m_s, b[i].vy_m_s) << "step " << i;
    ASSERT_EQ(a[i].vz_m_s, b[i].vz_m_s) << "step " << i;
    ASSERT_EQ(a[i].x_m, b[i].x_m) << "step " << i;
    ASSERT_EQ(a[i].vx_m_s, b[i].vx_m_s) << "step " << i;
    ASSERT_EQ(a[i].heading_rad, b[i].heading_rad) << "step " << i;
  }
}

FlightParams short_run() {
  FlightParams p = paper_defaults();
  p.simulation.duration_s = 1.5;
  p.stroke.phase_rad = 0.7;  // a flock member's
  return p;
}

TEST(StrokeTable, AFlightWithItIsTheFlightWithoutItToTheBit) {
  const FlightParams p = short_run();
  const auto table = make_stroke_table(p);
  EXPECT_EQ(table->at_step.size(), 18001u);  // 1.5 s at 1/12000 s, both ends
  EXPECT_EQ(table->at_mid.size(), 18000u);
  FlightModel plain = make_flight_model(p);
  FlightModel tabled = plain;
  tabled.stroke_table = table;
  expect_same_bits(every_step(plain), every_step(tabled));
  // Other controls, the same stroke: what a trim's runs share.
  FlightParams q = p;
  q.stroke.phi_up_rad = deg_to_rad(30.0);
  FlightModel other = make_flight_model(q);
  FlightModel other_tabled = other;
  other_tabled.stroke_table = table;
  expect_same_bits(every_step(other), every_step(other_tabled));
  // The 3D step too: a banked schedule from off the plane.
  ControlSchedule banked;
  for (int k = 0; k < 30; ++k) banked.half_strokes.push_back({k % 2 ? 0.0 : 14.0, 8.0});
  banked.end_s = 1.5;
  FlightParams unphased = p;
  unphased.stroke.phase_rad = 0.0;  // a schedule's stroke
  FlightModel turning = make_flight_model(unphased, banked);
  FlightModel turning_tabled = turning;
  turning_tabled.stroke_table = make_stroke_table(unphased);
  const State start{0.0, 0.0, 0.0, 1.0, 0.3, 0.0, 0.2};
  expect_same_bits(every_step(turning, start), every_step(turning_tabled, start));
}

TEST(StrokeTable, ATableForAnotherStrokeOrStepIsNotUsed) {
  const FlightParams p = short_run();
  const auto table = make_stroke_table(p);
  EXPECT_TRUE(stroke_table_fits(*table, p, 18000));
  EXPECT_FALSE(stroke_table_fits(*table, p, 18001)) << "a longer run than the table";
  FlightParams other_phase = p;
  other_phase.stroke.phase_rad = 0.0;
  EXPECT_FALSE(stroke_table_fits(*table, other_phase, 100));
  FlightParams other_frequency = p;
  other_frequency.stroke.frequency_hz = 11.0;
  EXPECT_FALSE(stroke_table_fits(*table, other_frequency, 100));
  FlightParams other_step = p;
  other_step.simulation.time_step_s = 1.0 / 6000.0;
  EXPECT_FALSE(stroke_table_fits(*table, other_step, 100));
  // A model handed an unfitting table flies its own stroke.
  FlightModel m = make_flight_model(other_frequency);
  FlightModel with_wrong = m;
  with_wrong.stroke_table = table;
  expect_same_bits(every_step(m), every_step(with_wrong));
}

}  // namespace
}  // namespace papilio::physics
