#pragma once
// Drag-only aerodynamics of MODEL.md §1-4 (paper eqs. 1-10), as pure functions.

#include "physics/params.h"
#include "physics/wing_shape.h"

namespace papilio::physics {

// One wing flapping at omega with the body still (eqs. 2, 4, 6):
// F = ½ ρ C_d ω² S2, τ = ½ ρ C_d ω² S3.
double flap_force_n(const AirParams& air, const SpanMoments& moments, double omega_rad_s);
double flap_torque_n_m(const AirParams& air, const SpanMoments& moments, double omega_rad_s);

// The paper's two efficiencies (§3). Both are independent of ω.
// speed efficiency = F / v_w² = ½ ρ C_d S2 / L²;  torque efficiency = F / τ = S2 / S3.
double speed_efficiency_kg_m(const AirParams& air, const SpanMoments& moments,
                             double wing_length_m);
double torque_efficiency_per_m(const SpanMoments& moments);

struct WingForces {
  double fy_n = 0;
  double fz_n = 0;
};

// Coefficient ρ C_d S2 / L² of eqs. 8-9 for both wings together
// (¼ ρ C_d L W for the widening wing, the paper's printed coefficient).
double tilted_wing_coefficient_kg_m(const AirParams& air, const SpanMoments& moments,
                                    double wing_length_m);

// Eqs. 7-9, signed: v_w' = L ω - v_z sin φ, F_y = -k v_w'|v_w'| cos φ, F_z = +k v_w'|v_w'| sin φ.
WingForces tilted_wing_forces(double coefficient_kg_m, double wing_length_m, double omega_rad_s,
                              double phi_rad, double vz_m_s);

// Eq. 10, signed so drag always opposes the velocity component.
double body_drag_n(const AirParams& air, double body_area_m2, double velocity_m_s);

}  // namespace papilio::physics
