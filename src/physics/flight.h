#pragma once
// Equations of motion (MODEL.md §6, paper eq. 11 with the gravity term), in the
// 3D extension of MODEL.md §8 (docs/flight-model-3d.md):
//   m ÿ = F_up cos β cos θ + F_by - m g
//   m a_f = F_f cos θ + F_bf,   m a_l = F_up sin β cos θ + F_bl,
//   ψ' = (a_l + v_l / τ) v_f / (v_f² + v_s²)
// with (F_f, F_up) eqs. 8-9 in the heading frame (forward f, left l, up y).
// With β = 0 from a start in the y-z plane (ψ = 0, x = v_x = 0) every operation on
// (y, z, v_y, v_z) is the planar one of §6, so the paper's flight is reproduced bit for bit.
// State is a plain struct; FlightModel holds the constants derived once from
// FlightParams and the controls, so the step does no quadrature.

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "physics/aerodynamics.h"
#include "physics/controls.h"
#include "physics/params.h"
#include "physics/rk4.h"
#include "physics/stroke.h"
#include "physics/stroke_table.h"

namespace papilio::physics {

// Planar members first, so {y, z, vy, vz} still builds a state in the y-z plane.
struct State {
  double y_m = 0, z_m = 0, vy_m_s = 0, vz_m_s = 0;
  double x_m = 0, vx_m_s = 0;
  double heading_rad = 0;  // ψ: the forward axis is (sin ψ, 0, cos ψ); 0 flies along +z
};

inline State operator+(const State& a, const State& b) {
  return {a.y_m + b.y_m, a.z_m + b.z_m,       a.vy_m_s + b.vy_m_s,          a.vz_m_s + b.vz_m_s,
          a.x_m + b.x_m, a.vx_m_s + b.vx_m_s, a.heading_rad + b.heading_rad};
}
inline State operator*(const State& a, double s) {
  return {a.y_m * s, a.z_m * s,    a.vy_m_s * s,     a.vz_m_s * s,
          a.x_m * s, a.vx_m_s * s, a.heading_rad * s};
}

// One half-stroke's controls with their sines and cosines, computed once.
struct ControlTrig {
  double phi_rad = 0, sin_phi = 0, cos_phi = 1;
  double bank_rad = 0, sin_bank = 0, cos_bank = 1;
};
ControlTrig control_trig(double phi_rad, double bank_rad);

struct FlightModel {
  FlightParams params;
  SpanMoments moments;
  double wing_coefficient_kg_m = 0;  // ρ C_d S2 / L², eqs. 8-9
  double body_coefficient_kg_m = 0;  // ½ ρ C_d A_b, eq. 10
  double inverse_mass_per_kg = 0;    // for the lateral terms only: y and z divide by m as §6 does
  // Without a schedule: [0] is φ_up, [1] is φ_down (MODEL.md §6), β = 0.
  // With one: [k] is half-stroke k; times past the last row keep the last row.
  std::vector<ControlTrig> controls;
  bool scheduled = false;
  bool moving_air = false;  // params.air.wind is not still: velocities are taken relative to it
  // The stroke's sines and cosines computed once for many runs of one
  // butterfly (stroke_table.h); used where it fits the run, else ignored.
  std::shared_ptr<const StrokeTable> stroke_table;
};

// The paper's flight: φ_up on upstrokes, φ_down on downstrokes, no bank.
FlightModel make_flight_model(const FlightParams& params);
// A scheduled flight; it lasts until schedule.end_s (params.simulation.duration_s is replaced).
FlightModel make_flight_model(const FlightParams& params, const ControlSchedule& schedule);

inline const ControlTrig& controls_at(const FlightModel& m, double t_s, bool omega_up) {
  if (!m.scheduled) return m.controls[omega_up ? 0 : 1];
  const std::int64_t k = half_stroke_index(m.params.stroke, t_s, omega_up);
  const auto last = static_cast<std::int64_t>(m.controls.size()) - 1;
  return m.controls[static_cast<std::size_t>(k < last ? k : last)];
}

// The time-only part of eq. 11: stroke angle, rate and the controls at one instant.
struct StrokeKinematics {
  double t_s = 0;
  StrokeSample stroke;
  double cos_theta = 1;
  const ControlTrig* control = nullptr;
};

inline StrokeKinematics kinematics_at(const FlightModel& m, double t) {
  StrokeKinematics k;
  k.t_s = t;
  k.stroke = stroke_at(m.params.stroke, t);
  k.cos_theta = std::cos(k.stroke.theta_rad);
  k.control = &controls_at(m, t, k.stroke.omega_rad_s > 0.0);
  k.stroke.phi_rad = k.control->phi_rad;
  k.stroke.bank_rad = k.control->bank_rad;
  return k;
}

// kinematics_at from a stroke table's point for time t: the same numbers.
inline StrokeKinematics kinematics_from(const FlightModel& m, double t, const StrokePoint& p) {
  StrokeKinematics k;
  k.t_s = t;
  k.stroke.theta_rad = p.theta_rad;
  k.stroke.omega_rad_s = p.omega_rad_s;
  k.cos_theta = p.cos_theta;
  k.control = &controls_at(m, t, p.omega_rad_s > 0.0);
  k.stroke.phi_rad = k.control->phi_rad;
  k.stroke.bank_rad = k.control->bank_rad;
  return k;
}

// The heading's sine and cosine; ψ = 0 (the planar flight) costs no trigonometry
// and keeps the sign of a zero.
struct Heading {
  double sin_psi = 0, cos_psi = 1;
};
inline Heading heading_of(const State& x) {
  if (x.heading_rad == 0.0) return {x.heading_rad, 1.0};
  return {std::sin(x.heading_rad), std::cos(x.heading_rad)};
}

// Everything eq. 11 uses at time t, exposed for trajectories and the renderer.
struct ForceSample {
  StrokeSample stroke;
  WingForces wing;       // eqs. 8-9 in the heading frame (up, forward), before cos θ and bank
  double fy_n = 0;       // F_up cos β cos θ: the wing's vertical force in eq. 11
  double fz_n = 0;       // world z part of the wing force (F_f cos θ when ψ = 0)
  double fx_n = 0;       // world x part of the wing force
  double forward_n = 0;  // F_f cos θ, along the heading
  double lateral_n = 0;  // F_up sin β cos θ, to the butterfly's left
};

// The butterfly's velocity relative to the air (MODEL.md §8 "Wind"): its own
// minus the wind's at its body. In still air it is the state's own, untouched.
struct AirRelative {
  double vx_m_s = 0, vy_m_s = 0, vz_m_s = 0;
};

inline AirRelative air_relative(const FlightModel& m, const StrokeKinematics& k, const State& x) {
  if (!m.moving_air) return {x.vx_m_s, x.vy_m_s, x.vz_m_s};
  const AirVelocity u = wind_at(m.params.air.wind, x.x_m, x.y_m, x.z_m, k.t_s);
  return {x.vx_m_s - u.x_m_s, x.vy_m_s - u.y_m_s, x.vz_m_s - u.z_m_s};
}

inline ForceSample forces_with(const FlightModel& m, const StrokeKinematics& k,
                               const AirRelative& v, const Heading& h) {
  const ControlTrig& c = *k.control;
  // Eq. 7 with the forward airspeed along the heading: v_f = v · (sin ψ, 0, cos ψ).
  const double v_forward = v.vx_m_s * h.sin_psi + v.vz_m_s * h.cos_psi;
  const double v_normal =
      m.params.butterfly.wing_length_m * k.stroke.omega_rad_s - v_forward * c.sin_phi;
  const double push = m.wing_coefficient_kg_m * v_normal * std::abs(v_normal);
  ForceSample f;
  f.stroke = k.stroke;
  f.wing = {-push * c.cos_phi, push * c.sin_phi};
  // Banking rotates the body's up axis about the heading: up -> up cos β + left sin β.
  f.fy_n = f.wing.fy_n * c.cos_bank * k.cos_theta;
  f.forward_n = f.wing.fz_n * k.cos_theta;
  f.lateral_n = f.wing.fy_n * c.sin_bank * k.cos_theta;
  f.fz_n = f.forward_n * h.cos_psi - f.lateral_n * h.sin_psi;
  f.fx_n = f.forward_n * h.sin_psi + f.lateral_n * h.cos_psi;
  return f;
}

inline ForceSample forces_at(const FlightModel& m, double t, const State& x) {
  const StrokeKinematics k = kinematics_at(m, t);
  return forces_with(m, k, air_relative(m, k, x), heading_of(x));
}

inline State derivative(const FlightModel& m, const StrokeKinematics& k, const State& x) {
  const Heading h = heading_of(x);
  const AirRelative v = air_relative(m, k, x);
  const ForceSample f = forces_with(m, k, v, h);
  const double mass = m.params.butterfly.mass_kg;
  const double c = m.body_coefficient_kg_m;
  // Eq. 10 per axis of the heading frame (forward, left, up), on the airspeed:
  // turning about the vertical does not change the drag.
  const double v_forward = v.vx_m_s * h.sin_psi + v.vz_m_s * h.cos_psi;
  const double v_left = v.vx_m_s * h.cos_psi - v.vz_m_s * h.sin_psi;
  const double body_y = -c * v.vy_m_s * std::abs(v.vy_m_s);
  const double body_f = -c * v_forward * std::abs(v_forward);
  const double body_l = -c * v_left * std::abs(v_left);
  const double a_forward = (f.forward_n + body_f) / mass;
  const double f_left = f.lateral_n + body_l;
  const double a_left = f_left * m.inverse_mass_per_kg;
  // A coordinated turn: the heading follows the velocity's direction, which the
  // lateral acceleration turns at a_l / v_f, and weathervanes into it, taking out
  // a sideslip v_l / v_f within τ; v_s keeps both finite in a hover.
  const double v_s = m.params.butterfly.heading_speed_scale_m_s;
  const double tau = m.params.butterfly.heading_alignment_time_s;
  const double heading_rate =
      (f_left / mass + v_left / tau) * v_forward / (v_forward * v_forward + v_s * v_s);
  return {x.vy_m_s,
          x.vz_m_s,
          (f.fy_n + body_y) / mass - m.params.air.gravity_m_s2,
          a_forward * h.cos_psi - a_left * h.sin_psi,
          x.vx_m_s,
          a_forward * h.sin_psi + a_left * h.cos_psi,
          heading_rate};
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
  return step_with(m, kinematics_at(m, t), kinematics_at(m, t + 0.5 * h), kinematics_at(m, t + h),
                   h, x);
}

inline bool is_finite(const State& x) {
  return std::isfinite(x.y_m) && std::isfinite(x.z_m) && std::isfinite(x.vy_m_s) &&
         std::isfinite(x.vz_m_s) && std::isfinite(x.x_m) && std::isfinite(x.vx_m_s) &&
         std::isfinite(x.heading_rad);
}

}  // namespace papilio::physics
