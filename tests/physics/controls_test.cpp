// Half-strokes of a stroke with a phase (a flock's members, planned): their
// times are the stroke's own reversals, and a schedule flies as the stroke does.
#include "physics/controls.h"

#include <cmath>

#include <gtest/gtest.h>

#include "physics/simulation.h"
#include "physics/stroke.h"

namespace papilio::physics {
namespace {

constexpr double kTwoPi = 2 * 3.141592653589793;

TEST(Controls, PhasedHalfStrokesEndAtTheStrokesOwnReversals) {
  for (double share : {0.0, 0.1, 0.2499, 0.3, 0.5, 0.6, 0.7499, 0.74999, 0.9, 1.0}) {
    StrokeParams s = paper_defaults().stroke;
    s.phase_rad = kTwoPi * share;
    int empty = 0;
    for (std::int64_t k = 0; k < 40; ++k) {
      const double a = half_stroke_start_s(s, k), e = half_stroke_end_s(s, k);
      ASSERT_GE(e, a) << share << " " << k;
      if (k > 0) {
        EXPECT_EQ(a, half_stroke_end_s(s, k - 1));
      }
      if (a > 0) {  // (half-stroke 1 starts at 0 after an empty half-stroke 0)
        // ω changes sign at the end of each half-stroke.
        EXPECT_LT(stroke_at(s, a + 1e-7).omega_rad_s * stroke_at(s, a - 1e-7).omega_rad_s, 0.0)
            << "not a reversal? " << share << " " << k;
      }
      if (e == a) {
        ++empty;  // only half-stroke 0, when the stroke starts in its downstroke
        EXPECT_EQ(k, 0);
        continue;
      }
      const double mid = 0.5 * (a + e);
      const bool up = stroke_at(s, mid).omega_rad_s > 0;
      EXPECT_EQ(up, k % 2 == 0) << share << " " << k;  // even ones are upstrokes
      EXPECT_EQ(half_stroke_index(s, mid, up), k);
      EXPECT_LT(std::abs(stroke_at(s, e).omega_rad_s), 1e-6 * s.frequency_hz) << share << " " << k;
    }
    EXPECT_EQ(empty, share > 0.25 && share < 0.75 ? 1 : 0) << share;
  }
}

TEST(Controls, APhasedConstantScheduleFliesAsTheStrokeDoes) {
  FlightParams p = paper_defaults();
  p.simulation.duration_s = 0.5;
  p.stroke.phase_rad = kTwoPi * 0.4;
  const ControlSchedule c =
      constant_schedule(p.stroke, rad_to_deg(p.stroke.phi_up_rad),
                        rad_to_deg(p.stroke.phi_down_rad), p.simulation.duration_s);
  EXPECT_EQ(static_cast<std::int64_t>(c.half_strokes.size()),
            half_stroke_count(p.stroke, p.simulation.duration_s));
  const State a = run_flight(make_flight_model(p), [](std::int64_t, double, const State&) {});
  const State b = run_flight(make_flight_model(p, c), [](std::int64_t, double, const State&) {});
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.z_m, b.z_m);
  EXPECT_EQ(a.vz_m_s, b.vz_m_s);
}

}  // namespace
}  // namespace papilio::physics
