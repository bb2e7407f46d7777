#include "physics/aerodynamics.h"

#include <cmath>

namespace papilio::physics {

double flap_force_n(const AirParams& air, const SpanMoments& m, double omega) {
  return 0.5 * air.density_kg_m3 * air.drag_coefficient * omega * omega * m.s2_m4;
}

double flap_torque_n_m(const AirParams& air, const SpanMoments& m, double omega) {
  return 0.5 * air.density_kg_m3 * air.drag_coefficient * omega * omega * m.s3_m5;
}

double speed_efficiency_kg_m(const AirParams& air, const SpanMoments& m, double L) {
  // F / v_w² with v_w = L ω (eq. 5).
  return 0.5 * air.density_kg_m3 * air.drag_coefficient * m.s2_m4 / (L * L);
}

double torque_efficiency_per_m(const SpanMoments& m) { return m.s2_m4 / m.s3_m5; }

double tilted_wing_coefficient_kg_m(const AirParams& air, const SpanMoments& m, double L) {
  // Two wings, each ½ ρ C_d S2 ω², with v_w' standing in for L ω (eq. 7).
  return air.density_kg_m3 * air.drag_coefficient * m.s2_m4 / (L * L);
}

WingForces tilted_wing_forces(double k, double L, double omega, double phi, double vz) {
  const double v_normal = L * omega - vz * std::sin(phi);
  const double push = k * v_normal * std::abs(v_normal);
  return {-push * std::cos(phi), push * std::sin(phi)};
}

double body_drag_n(const AirParams& air, double area, double v) {
  return -0.5 * air.density_kg_m3 * air.drag_coefficient * area * v * std::abs(v);
}

}  // namespace papilio::physics
