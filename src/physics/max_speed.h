#pragma once
// Largest forward speed of MODEL.md §5 (paper §4, Fig. 3): the largest v_z at
// which the best tilt's F_z (at θ = 0, ω = mean |ω|) still exceeds body drag.

#include "physics/flight.h"

namespace papilio::physics {

// Largest F_z over φ in [-90°, 90°] on the upstroke (ω = +omega) or downstroke (-omega).
struct BestThrust {
  double fz_n = 0;
  double phi_rad = 0;
};
BestThrust best_forward_thrust(const FlightModel& m, double omega_rad_s, double vz_m_s);

struct MaxSpeed {
  double sweep_m_s = 0;           // 1 cm/s steps, the paper's procedure
  double closed_form_m_s = 0;     // v_max = L ω̄ (8 S2 / (27 L² A_b))^(1/3)
  double best_phi_deg = 0;        // tilt at the sweep's speed
  bool closed_form_valid = true;  // needs v_max >= L ω̄ / 3 (sin φ* <= 1)
  double omega_rad_s = 0;
};
MaxSpeed max_forward_speed(const FlightModel& m, double speed_step_m_s = 0.01);

}  // namespace papilio::physics
