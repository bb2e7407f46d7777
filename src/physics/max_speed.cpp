#include "physics/max_speed.h"

#include <cmath>
#include <numbers>

namespace papilio::physics {

BestThrust best_forward_thrust(const FlightModel& m, double omega, double vz) {
  const double L = m.params.butterfly.wing_length_m;
  auto fz = [&](double phi) {
    return tilted_wing_forces(m.wing_coefficient_kg_m, L, omega, phi, vz).fz_n;
  };
  // A coarse scan finds the peak's neighbourhood (F_z has one peak per sign of φ);
  // golden-section search then refines it to well below a microradian.
  constexpr int samples = 1800;
  const double lo = -std::numbers::pi / 2, hi = std::numbers::pi / 2;
  const double d = (hi - lo) / samples;
  int best = 0;
  for (int i = 1; i <= samples; ++i)
    if (fz(lo + i * d) > fz(lo + best * d)) best = i;
  double a = std::max(lo, lo + (best - 1) * d), b = std::min(hi, lo + (best + 1) * d);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), e = a + r * (b - a);
  for (int it = 0; it < 80; ++it) {
    if (fz(c) > fz(e)) {
      b = e;
      e = c;
      c = b - r * (b - a);
    } else {
      a = c;
      c = e;
      e = a + r * (b - a);
    }
  }
  const double phi = 0.5 * (a + b);
  return {fz(phi), phi};
}

MaxSpeed max_forward_speed(const FlightModel& m, double dv) {
  MaxSpeed out;
  const double omega = mean_angular_speed_rad_s(m.params.stroke);
  out.omega_rad_s = omega;
  const double L = m.params.butterfly.wing_length_m;
  const double A = m.params.butterfly.body_area_m2;
  const double limit = 100.0;  // m/s; far beyond any butterfly, guards the loop
  for (int k = 1; k * dv <= limit; ++k) {
    const double vz = k * dv;
    const BestThrust t = best_forward_thrust(m, omega, vz);
    if (t.fz_n <= -body_drag_n(m.params.air, A, vz)) break;
    out.sweep_m_s = vz;
    out.best_phi_deg = rad_to_deg(t.phi_rad);
  }
  const double v_tip = L * omega;
  out.closed_form_m_s = v_tip * std::cbrt(8.0 * m.moments.s2_m4 / (27.0 * L * L * A));
  out.closed_form_valid = out.closed_form_m_s >= v_tip / 3.0;
  return out;
}

}  // namespace papilio::physics
