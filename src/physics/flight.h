#pragma once
// Equations of motion (MODEL.md §6, paper eq. 11 with the gravity term):
//   m ÿ = F_y cos θ + F_by - m g,   m z̈ = F_z cos θ + F_bz
// State (y, z, v_y, v_z) is a plain struct; FlightModel holds the constants
// derived once from FlightParams so the step does no quadrature.

#include <cmath>

#include "physics/aerodynamics.h"
#include "physics/params.h"
#include "physics/rk4.h"
#include "physics/stroke.h"

namespace papilio::physics {

struct State {
  double y_m = 0, z_m = 0, vy_m_s = 0, vz_m_s = 0;
};

inline State operator+(const State& a, const State& b) {
  return {a.y_m + b.y_m, a.z_m + b.z_m, a.vy_m_s + b.vy_m_s, a.vz_m_s + b.vz_m_s};
}
inline State operator*(const State& a, double s) {
  return {a.y_m * s, a.z_m * s, a.vy_m_s * s, a.vz_m_s * s};
}

struct FlightModel {
  FlightParams params;
  SpanMoments moments;
  double wing_coefficient_kg_m = 0;  // ρ C_d S2 / L², eqs. 8-9
  double body_coefficient_kg_m = 0;  // ½ ρ C_d A_b, eq. 10
  // φ takes only two values (MODEL.md §6), so its sine and cosine are constants.
  double sin_phi_up = 0, cos_phi_up = 1, sin_phi_down = 0, cos_phi_down = 1;
};

FlightModel make_flight_model(const FlightParams& params);

// The time-only part of eq. 11: stroke angle, rate and tilt at one instant.
struct StrokeKinematics {
  StrokeSample stroke;
  double cos_theta = 1, sin_phi = 0, cos_phi = 1;
};

inline StrokeKinematics kinematics_at(const FlightModel& m, double t) {
  StrokeKinematics k;
  k.stroke = stroke_at(m.params.stroke, t);
  k.cos_theta = std::cos(k.stroke.theta_rad);
  const bool up = k.stroke.omega_rad_s > 0.0;
  k.sin_phi = up ? m.sin_phi_up : m.sin_phi_down;
  k.cos_phi = up ? m.cos_phi_up : m.cos_phi_down;
  return k;
}

// Everything eq. 11 uses at time t, exposed for trajectories and the renderer.
struct ForceSample {
  StrokeSample stroke;
  WingForces wing;  // eqs. 8-9 before the cos θ factor
  double fy_n = 0;  // F_y cos θ, the wing's vertical force in eq. 11
  double fz_n = 0;  // F_z cos θ
};

inline ForceSample forces_with(const FlightModel& m, const StrokeKinematics& k, const State& x) {
  // Eqs. 7-9 with the precomputed sin φ, cos φ (same formula as tilted_wing_forces).
  const double v_normal =
      m.params.butterfly.wing_length_m * k.stroke.omega_rad_s - x.vz_m_s * k.sin_phi;
  const double push = m.wing_coefficient_kg_m * v_normal * std::abs(v_normal);
  ForceSample f;
  f.stroke = k.stroke;
  f.wing = {-push * k.cos_phi, push * k.sin_phi};
  f.fy_n = f.wing.fy_n * k.cos_theta;
  f.fz_n = f.wing.fz_n * k.cos_theta;
  return f;
}

inline ForceSample forces_at(const FlightModel& m, double t, const State& x) {
  return forces_with(m, kinematics_at(m, t), x);
}

inline State derivative(const FlightModel& m, const StrokeKinematics& k, const State& x) {
  const ForceSample f = forces_with(m, k, x);
  const double mass = m.params.butterfly.mass_kg;
  const double body_y = -m.body_coefficient_kg_m * x.vy_m_s * std::abs(x.vy_m_s);
  const double body_z = -m.body_coefficient_kg_m * x.vz_m_s * std::abs(x.vz_m_s);
  return {x.vy_m_s, x.vz_m_s, (f.fy_n + body_y) / mass - m.params.air.gravity_m_s2,
          (f.fz_n + body_z) / mass};
}

inline State derivative(const FlightModel& m, double t, const State& x) {
  return derivative(m, kinematics_at(m, t), x);
}

// RK4 with the stroke evaluated once per stage time (stages 2 and 3 share one).
inline State step_with(const FlightModel& m, const StrokeKinematics& at_start,
                       const StrokeKinematics& at_mid, const StrokeKinematics& at_end, double h,
                       const State& x) {
  return rk4_step_staged([&](const State& s) { return derivative(m, at_start, s); },
                         [&](const State& s) { return derivative(m, at_mid, s); },
                         [&](const State& s) { return derivative(m, at_end, s); }, h, x);
}

// The one step function: advance the state from t by h with RK4.
inline State step(const FlightModel& m, double t, double h, const State& x) {
  return step_with(m, kinematics_at(m, t), kinematics_at(m, t + 0.5 * h),
                   kinematics_at(m, t + h), h, x);
}

}  // namespace papilio::physics
