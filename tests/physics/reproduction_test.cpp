// Reproduction of the paper's results (MODEL.md §7) with the default scene.
// Each test states its tolerance against MODEL.md §7's numbers.
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "physics/analysis.h"
#include "physics/max_speed.h"
#include "physics/simulation.h"
#include "physics/trim.h"

namespace papilio::physics {
namespace {

const FlightSummary& default_summary() {
  static const FlightSummary s = summarize_flight(make_flight_model(paper_defaults()));
  return s;
}

TEST(Reproduction, MeanForwardSpeedIs340cmPerSecondWithin3) {
  EXPECT_NEAR(default_summary().mean_forward_speed_m_s, 3.40, 0.03);
}

TEST(Reproduction, FlightIsLevelOverTheSecondHalfWithin1cmPerSecond) {
  EXPECT_NEAR(default_summary().mean_climb_rate_m_s, 0.0, 0.01);
}

TEST(Reproduction, DescendsFirstThenLevels) {
  const FlightModel m = make_flight_model(paper_defaults());
  double min_y_before_5s = std::numeric_limits<double>::infinity();
  double y_at_10 = 0, y_at_15 = 0;
  run_flight(m, [&](std::int64_t i, double t, const State& x) {
    if (t < 5.0) min_y_before_5s = std::min(min_y_before_5s, x.y_m);
    if (i == 120000) y_at_10 = x.y_m;
    if (i == 180000) y_at_15 = x.y_m;
  });
  EXPECT_LT(min_y_before_5s, -1.0);
  // Levelled: the third and fourth quarters each drift less than 10 cm (1 cm/s).
  EXPECT_NEAR(y_at_15 - y_at_10, 0.0, 0.05);
  EXPECT_NEAR(default_summary().final_state.y_m - y_at_15, 0.0, 0.05);
}

TEST(Reproduction, TrimLandsOn12_77DegreesWithin0_02) {
  const TrimResult r = trim_phi_up(paper_defaults());
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_NEAR(r.phi_up_deg, 12.77, 0.02);
  EXPECT_NEAR(r.residual_climb_rate_m_s, 0.0, 1e-4);
}

TEST(Reproduction, MaxSpeedIs438cmPerSecondAtOneSquareCentimetre) {
  const MaxSpeed m = max_forward_speed(make_flight_model(paper_defaults()));
  EXPECT_NEAR(m.sweep_m_s, 4.38, 0.01);
  EXPECT_NEAR(m.closed_form_m_s, 4.38, 0.01);
  EXPECT_NEAR(m.sweep_m_s, m.closed_form_m_s, 0.01);
  EXPECT_TRUE(m.closed_form_valid);
}

TEST(Reproduction, MaxSpeedIsThePapers380cmPerSecondAt1_53SquareCentimetres) {
  FlightParams p = paper_defaults();
  p.butterfly.body_area_m2 = 1.53e-4;
  const MaxSpeed m = max_forward_speed(make_flight_model(p));
  EXPECT_NEAR(m.sweep_m_s, 3.80, 0.01);
  EXPECT_NEAR(m.closed_form_m_s, 3.80, 0.01);
  EXPECT_NEAR(m.sweep_m_s, m.closed_form_m_s, 0.01);
}

TEST(Reproduction, Figure3LargestForwardForceFallsAsSpeedRisesAndRangesWiden) {
  const FlightModel m = make_flight_model(paper_defaults());
  const std::vector<double> speeds = {0.0, 2.0, 4.0};
  const auto points = force_curves(m, speeds, deg_to_rad(0.5));
  double prev_max_fz = std::numeric_limits<double>::infinity();
  double prev_fy_range = 0, prev_fz_range = 0;
  for (double vz : speeds) {
    double max_fz = -1e9, min_fz = 1e9, max_fy = -1e9, min_fy = 1e9;
    for (const ForcePoint& p : points) {
      if (p.vz_m_s != vz) continue;
      max_fz = std::max(max_fz, p.fz_n), min_fz = std::min(min_fz, p.fz_n);
      max_fy = std::max(max_fy, p.fy_n), min_fy = std::min(min_fy, p.fy_n);
    }
    EXPECT_LT(max_fz, prev_max_fz) << "v_z = " << vz;
    EXPECT_GT(max_fy - min_fy, prev_fy_range) << "v_z = " << vz;
    EXPECT_GT(max_fz - min_fz, prev_fz_range) << "v_z = " << vz;
    prev_max_fz = max_fz, prev_fy_range = max_fy - min_fy, prev_fz_range = max_fz - min_fz;
  }
}

TEST(Gravity, WithoutItThePrintedEquationClimbsWithoutBound) {
  FlightParams p = paper_defaults();
  p.air.gravity_m_s2 = 0.0;
  const FlightSummary s = summarize_flight(make_flight_model(p));
  EXPECT_GT(s.mean_climb_rate_m_s, 0.5);  // m/s, still climbing at the end
  EXPECT_GT(s.final_state.y_m, 10.0);
  p.simulation.duration_s = 40.0;
  EXPECT_GT(summarize_flight(make_flight_model(p)).final_state.y_m, s.final_state.y_m + 5.0);
}

}  // namespace
}  // namespace papilio::physics
