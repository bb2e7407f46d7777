#pragma once
// The paper's §3-4 analyses as data: shape efficiencies (eqs. 4-6) and the
// force curves of Fig. 3 (eqs. 8-9).

#include <vector>

#include "physics/flight.h"

namespace papilio::physics {

struct ShapeReport {
  WingShape shape = WingShape::widening;
  SpanMoments moments;
  double force_coefficient = 0;        // F / (α v_w²) from quadrature; paper: 1/24, 1/8, 1/12
  double torque_coefficient = 0;       // τ / (α L v_w²); paper: 1/40, 1/10, 1/16
  double paper_force_coefficient = 0;  // 0 for a measured planform: the paper has none
  double paper_torque_coefficient = 0;
  double wing_length_m = 0;            // L: the span
  double area_m2 = 0;                  // one wing's, ∫ c dx_s (W L / 2 for the paper's)
  double speed_efficiency_kg_m = 0;    // F / v_w²
  double torque_efficiency_per_m = 0;  // F / τ
};

// With α = ρ C_d L W (eq. 5): F = ½ ρ C_d ω² S2 = α v_w² · S2 / (2 W L³).
std::vector<ShapeReport> analyze_shapes(const AirParams& air, double wing_length_m,
                                        double wing_width_m);

// A measured planform (WingShape::mesh) by the same quadrature, its
// coefficients taken with the width W = 2 area / L that gives the paper's
// shapes their area, so the rows compare.
ShapeReport analyze_planform(const AirParams& air, const Planform& planform);

struct ForcePoint {
  double vz_m_s = 0;
  bool upstroke = true;  // ω = +ω̄ (up) or -ω̄ (down)
  double phi_rad = 0;
  double fy_n = 0;
  double fz_n = 0;
};

// Fig. 3: F_y, F_z at θ = 0 against φ in [-90°, 90°], both strokes, ω̄ = 4 Θ f.
std::vector<ForcePoint> force_curves(const FlightModel& m, const std::vector<double>& vz_m_s,
                                     double phi_step_rad);

}  // namespace papilio::physics
