#pragma once
// The planar flight of MODEL.md §6 (no bank, start in the y-z plane), as the
// paper states it: State (y, z, v_y, v_z). The 3D equations of flight.h reduce
// to exactly these operations there (tests/physics/flight_3d_test.cpp checks bit
// equality over the paper's whole flight); leaving out the lateral terms, which
// are exact zeros, halves the cost of a step (tests/bench/physics_bench.cpp).

#include <cmath>

#include "physics/flight.h"

namespace papilio::physics {

struct PlanarState {
  double y_m = 0, z_m = 0, vy_m_s = 0, vz_m_s = 0;
};

inline PlanarState operator+(const PlanarState& a, const PlanarState& b) {
  return {a.y_m + b.y_m, a.z_m + b.z_m, a.vy_m_s + b.vy_m_s, a.vz_m_s + b.vz_m_s};
}
inline PlanarState operator*(const PlanarState& a, double s) {
  return {a.y_m * s, a.z_m * s, a.vy_m_s * s, a.vz_m_s * s};
}

inline State to_state(const PlanarState& p) { return {p.y_m, p.z_m, p.vy_m_s, p.vz_m_s}; }
inline PlanarState to_planar(const State& s) { return {s.y_m, s.z_m, s.vy_m_s, s.vz_m_s}; }

// True when every control has zero bank, the air is still and the start is at
// rest sideways with ψ = 0: the flight stays in the plane x = start.x, and
// the 3D step's (y, z, v_y, v_z) are the planar step's to the bit (x enters
// them only through the wind).
bool is_planar(const FlightModel& m, const State& start);

inline PlanarState derivative(const FlightModel& m, const StrokeKinematics& k,
                              const PlanarState& x) {
  const ControlTrig& c = *k.control;
  const double v_normal =
      m.params.butterfly.wing_length_m * k.stroke.omega_rad_s - x.vz_m_s * c.sin_phi;
  const double push = m.wing_coefficient_kg_m * v_normal * std::abs(v_normal);
  // cos β = 1 exactly: the 3D path's F_up cos β cos θ is this F_up cos θ.
  const double fy = -push * c.cos_phi * k.cos_theta;
  const double fz = push * c.sin_phi * k.cos_theta;
  const double mass = m.params.butterfly.mass_kg;
  const double body_y = -m.body_coefficient_kg_m * x.vy_m_s * std::abs(x.vy_m_s);
  const double body_z = -m.body_coefficient_kg_m * x.vz_m_s * std::abs(x.vz_m_s);
  return {x.vy_m_s, x.vz_m_s, (fy + body_y) / mass - m.params.air.gravity_m_s2,
          (fz + body_z) / mass};
}

inline PlanarState step_with(const FlightModel& m, const StrokeKinematics& at_start,
                             const StrokeKinematics& at_mid, const StrokeKinematics& at_end,
                             double h, const PlanarState& x) {
  return rk4_step_staged([&](const PlanarState& s) { return derivative(m, at_start, s); },
                         [&](const PlanarState& s) { return derivative(m, at_mid, s); },
                         [&](const PlanarState& s) { return derivative(m, at_end, s); }, h, x);
}

}  // namespace papilio::physics
