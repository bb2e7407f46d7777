// The 3D extension (MODEL.md §8, docs/flight-model-3d.md): it reduces to the
// paper's planar flight bit for bit, a schedule replays it bit for bit, and a
// bank turns the flight as a coordinated turn does.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "physics/controls.h"
#include "physics/simulation.h"

namespace papilio::physics {
namespace {

struct Sample {
  double t;
  State x;
};

template <typename Integrated>
std::vector<Sample> run_as(const FlightModel& m, const State& start = {}) {
  std::vector<Sample> out;
  run_flight_as<Integrated>(
      m,
      [&](std::int64_t i, double t, const State& x) {
        if (i % 97 == 0) out.push_back({t, x});
      },
      start);
  return out;
}

void expect_same_planar_bits(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    // EXPECT_EQ on doubles is exact: the same bits (or ±0).
    ASSERT_EQ(a[i].x.y_m, b[i].x.y_m) << "t = " << a[i].t;
    ASSERT_EQ(a[i].x.z_m, b[i].x.z_m) << "t = " << a[i].t;
    ASSERT_EQ(a[i].x.vy_m_s, b[i].x.vy_m_s) << "t = " << a[i].t;
    ASSERT_EQ(a[i].x.vz_m_s, b[i].x.vz_m_s) << "t = " << a[i].t;
  }
}

TEST(Flight3d, ReducesToThePlanarFlightBitForBit) {
  const FlightModel m = make_flight_model(paper_defaults());
  const auto general = run_as<State>(m);
  expect_same_planar_bits(general, run_as<PlanarState>(m));
  for (const Sample& s : general) {
    ASSERT_EQ(s.x.x_m, 0.0);
    ASSERT_EQ(s.x.heading_rad, 0.0);
  }
}

// A flock member starts scattered sideways, at rest: it flies in the plane
// x = its start's, and run_flight takes the planar step for it, which is the
// 3D step's to the bit with x held.
TEST(Flight3d, AStartOffThePlaneFliesThePlanarStepsWithItsXHeld) {
  FlightParams p = paper_defaults();
  p.simulation.duration_s = 2.0;
  const FlightModel m = make_flight_model(p);
  const State start{0.2, -0.1, 0.0, 0.0, 0.37};  // y, z, vy, vz, x
  const auto general = run_as<State>(m, start);
  std::vector<Sample> chosen;
  run_flight(
      m,
      [&](std::int64_t i, double t, const State& x) {
        if (i % 97 == 0) chosen.push_back({t, x});
      },
      start);
  expect_same_planar_bits(general, chosen);
  for (std::size_t i = 0; i < general.size(); ++i) {
    ASSERT_EQ(general[i].x.x_m, 0.37);
    ASSERT_EQ(chosen[i].x.x_m, 0.37);
    ASSERT_EQ(general[i].x.vx_m_s, 0.0);
    ASSERT_EQ(general[i].x.heading_rad, 0.0);
  }
  EXPECT_TRUE(is_planar(m, start));
  EXPECT_FALSE(is_planar(m, State{0.0, 0.0, 0.0, 0.0, 0.37, 0.1}));  // moving sideways
}

TEST(Flight3d, ThePapersScheduleReplaysTheFlightBitForBit) {
  const FlightParams p = paper_defaults();
  const ControlSchedule schedule = constant_schedule(p.stroke, 12.77, 0.0, p.simulation.duration_s);
  EXPECT_EQ(schedule.half_strokes.size(), 401u);  // 20 s ends mid-upstroke 400
  const FlightModel scheduled = make_flight_model(p, schedule);
  EXPECT_TRUE(is_planar(scheduled, State{}));
  expect_same_planar_bits(run_as<PlanarState>(make_flight_model(p)), run_as<State>(scheduled));
}

TEST(Flight3d, HalfStrokesFollowTheStrokesOwnSignAtReversals) {
  const StrokeParams s;
  EXPECT_EQ(half_stroke_index(s, 0.0, true), 0);
  EXPECT_EQ(half_stroke_index(s, 0.0249, true), 0);
  EXPECT_EQ(half_stroke_index(s, 0.0251, false), 1);
  // At the reversal instant, either side is what the ω > 0 test chose.
  EXPECT_EQ(half_stroke_index(s, 0.025, true), 0);
  EXPECT_EQ(half_stroke_index(s, 0.025, false), 1);
  EXPECT_EQ(half_stroke_index(s, 0.075, true), 2);
  EXPECT_EQ(half_stroke_index(s, 0.075, false), 1);
  EXPECT_DOUBLE_EQ(half_stroke_start_s(s, 2), 0.075);
  EXPECT_DOUBLE_EQ(half_stroke_end_s(s, 2), 0.125);
  EXPECT_EQ(half_stroke_count(s, 0.025), 1);
  EXPECT_EQ(half_stroke_count(s, 0.026), 2);
  EXPECT_EQ(half_stroke_count(s, 20.0), 401);
}

// The paper's cruise with a constant bank from t = 10 s (level at 3.4 m/s by then).
FlightModel banked_cruise(double bank_deg, double phi_up_deg) {
  const FlightParams p = paper_defaults();
  ControlSchedule c = constant_schedule(p.stroke, phi_up_deg, 0.0, 14.0);
  for (std::size_t k = 200; k < c.half_strokes.size(); ++k) c.half_strokes[k].bank_deg = bank_deg;
  return make_flight_model(p, c);
}

TEST(Flight3d, ABankTurnsTheFlightToTheLeftAndTheHeadingFollowsTheVelocity) {
  const FlightModel m = banked_cruise(20.0, 12.77);
  EXPECT_FALSE(is_planar(m, State{}));
  const State end = run_flight(m, [](std::int64_t, double, const State&) {});
  EXPECT_GT(end.heading_rad, 0.5);  // positive bank: ψ grows, toward +x (left)
  EXPECT_GT(end.x_m, 1.0);
  // Coordinated: the heading is the horizontal velocity's direction (no sideslip),
  // up to the wing-beat's sway (a few degrees).
  const double velocity_heading = std::atan2(end.vx_m_s, end.vz_m_s);
  EXPECT_NEAR(std::remainder(end.heading_rad - velocity_heading, 2 * std::numbers::pi), 0.0, 0.1);
  // Mirror symmetry: a right bank turns the other way by the same amount.
  const State mirrored =
      run_flight(banked_cruise(-20.0, 12.77), [](std::int64_t, double, const State&) {});
  EXPECT_NEAR(mirrored.x_m, -end.x_m, 1e-9);
  EXPECT_NEAR(mirrored.heading_rad, -end.heading_rad, 1e-12);
  EXPECT_NEAR(mirrored.y_m, end.y_m, 1e-9);
}

TEST(Flight3d, TheTurnRadiusMatchesTheCoordinatedTurnRelation) {
  // A banked flight circles; tan β = v² / (g R) with R from the heading rate.
  const double bank_deg = 15.0;
  const FlightModel m = banked_cruise(bank_deg, 12.77);
  double psi_at_12 = 0, psi_at_14 = 0, speed_sum = 0;
  int speed_samples = 0;
  run_flight(m, [&](std::int64_t i, double t, const State& x) {
    if (i == 12 * 12000) psi_at_12 = x.heading_rad;
    if (t >= 12.0) {
      speed_sum += std::hypot(x.vx_m_s, x.vz_m_s);
      ++speed_samples;
    }
  });
  psi_at_14 = run_flight(m, [](std::int64_t, double, const State&) {}).heading_rad;
  const double v = speed_sum / speed_samples;
  const double turn_rate = (psi_at_14 - psi_at_12) / 2.0;
  const double radius = v / turn_rate;
  const double predicted = v * v / (9.8 * std::tan(bank_deg * std::numbers::pi / 180));
  // The relation holds for beat-mean forces; the wing force swings within a beat.
  EXPECT_NEAR(radius / predicted, 1.0, 0.15) << "R = " << radius << " m, v = " << v;
}

TEST(Flight3d, HoverWithABankHasAFiniteTurnRate) {
  // From rest with a bank: ψ' = a_l v_f / (v_f² + v_s²) is finite at v_f = 0.
  const FlightParams p = paper_defaults();
  ControlSchedule c = constant_schedule(p.stroke, 99.6, 80.4, 2.0);
  for (auto& h : c.half_strokes) h.bank_deg = 30.0;
  const State end = run_flight(make_flight_model(p, c), [](std::int64_t, double, const State& x) {
    ASSERT_TRUE(is_finite(x));
  });
  EXPECT_TRUE(std::isfinite(end.heading_rad));
  EXPECT_GT(std::abs(end.x_m), 0.01);  // the tilted force pushes it sideways
}

TEST(Flight3d, TheEquationsDoNotDependOnTheHeadingsDirection) {
  // A flight started heading +x equals the +z flight rotated by 90° (eq. 10 per
  // axis of the heading frame keeps the drag independent of the heading).
  const FlightParams p = paper_defaults();
  ControlSchedule c = constant_schedule(p.stroke, 12.77, 0.0, 1.0);
  for (auto& h : c.half_strokes) h.bank_deg = 10.0;
  const FlightModel m = make_flight_model(p, c);
  const double h = p.simulation.time_step_s;
  State along_z{}, along_x{};
  along_x.heading_rad = std::numbers::pi / 2;
  for (int i = 0; i < 12000; ++i) {
    along_z = step(m, i * h, h, along_z);
    along_x = step(m, i * h, h, along_x);
  }
  // Rotating by +90° about y takes (x, z) to (z, -x).
  EXPECT_NEAR(along_x.x_m, along_z.z_m, 1e-9);
  EXPECT_NEAR(along_x.z_m, -along_z.x_m, 1e-9);
  EXPECT_NEAR(along_x.y_m, along_z.y_m, 1e-9);
  EXPECT_NEAR(along_x.heading_rad - std::numbers::pi / 2, along_z.heading_rad, 1e-12);
}

}  // namespace
}  // namespace papilio::physics
