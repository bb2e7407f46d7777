// Signs and coefficients of eqs. 7-10 (MODEL.md §3-4) and the stroke (§6).
#include "physics/aerodynamics.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "physics/flight.h"
#include "physics/stroke.h"

namespace papilio::physics {
namespace {

TEST(TiltedWing, WideningCoefficientIsThePapersQuarterRhoCdLW) {
  const FlightModel m = make_flight_model(paper_defaults());
  EXPECT_NEAR(m.wing_coefficient_kg_m / (0.25 * 1.28 * 2.2 * 0.055 * 0.05), 1.0, 1e-9);
}

TEST(TiltedWing, SignsFollowThePapersText) {
  const double k = 0.01, L = 0.055, phi = deg_to_rad(20);
  // L ω > v_z sin φ: F_z > 0 (forward), F_y < 0 (upstroke pushes down).
  WingForces f = tilted_wing_forces(k, L, 60.0, phi, 1.0);
  EXPECT_GT(f.fz_n, 0);
  EXPECT_LT(f.fy_n, 0);
  // v_z sin φ > L ω: F_y > 0.
  f = tilted_wing_forces(k, L, 10.0, phi, 4.0);
  EXPECT_GT(f.fy_n, 0);
  EXPECT_LT(f.fz_n, 0);
  // Downstroke at φ = 0 pushes up with the magnitude of eq. 8.
  f = tilted_wing_forces(k, L, -60.0, 0.0, 3.0);
  EXPECT_NEAR(f.fy_n, k * (L * 60) * (L * 60), 1e-12);
  EXPECT_NEAR(f.fz_n, 0.0, 1e-15);
}

TEST(BodyDrag, OpposesTheVelocity) {
  const AirParams air;
  EXPECT_LT(body_drag_n(air, 1e-4, 3.0), 0);
  EXPECT_GT(body_drag_n(air, 1e-4, -3.0), 0);
  EXPECT_NEAR(body_drag_n(air, 1e-4, 2.0), -0.5 * 1.28 * 2.2 * 1e-4 * 4.0, 1e-15);
}

TEST(Stroke, CosineWaveWithPhiSwitch) {
  const StrokeParams s;
  const StrokeSample at0 = stroke_at(s, 0.0);
  EXPECT_EQ(at0.theta_rad, 0.0);
  EXPECT_NEAR(at0.omega_rad_s, std::numbers::pi * std::numbers::pi * 10, 1e-9);  // π² f
  EXPECT_EQ(at0.phi_rad, s.phi_up_rad);
  const StrokeSample down = stroke_at(s, 0.05);  // half a period: ω < 0
  EXPECT_LT(down.omega_rad_s, 0);
  EXPECT_EQ(down.phi_rad, s.phi_down_rad);
  EXPECT_NEAR(stroke_at(s, 0.025).theta_rad, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(mean_angular_speed_rad_s(s), 62.83, 0.01);
}

TEST(EquationsOfMotion, AtRestOnlyGravityAndWingForceAct) {
  const FlightModel m = make_flight_model(paper_defaults());
  const State d = derivative(m, 0.0, State{});
  const ForceSample f = forces_at(m, 0.0, State{});
  EXPECT_NEAR(d.vy_m_s, f.fy_n / 0.319e-3 - 9.8, 1e-9);
  EXPECT_NEAR(d.vz_m_s, f.fz_n / 0.319e-3, 1e-9);
  EXPECT_EQ(d.y_m, 0.0);
}

}  // namespace
}  // namespace papilio::physics
