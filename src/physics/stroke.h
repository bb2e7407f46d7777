#pragma once
// The flapping stroke of MODEL.md §6: θ(t) = Θ sin(2π f t), ω = dθ/dt, and the
// up/down φ switch (upstroke is ω > 0 and uses φ_up). A flock member's stroke
// runs ahead by its phase; the paper's has none (adding 0 changes no bit).

#include <cmath>
#include <numbers>

#include "physics/params.h"

namespace papilio::physics {

struct StrokeSample {
  double theta_rad = 0;
  double omega_rad_s = 0;
  double phi_rad = 0;   // the tilt in force at this instant (the paper's φ_up / φ_down)
  double bank_rad = 0;  // the bank β in force (MODEL.md §8)
};

inline StrokeSample stroke_at(const StrokeParams& s, double t_s) {
  const double angular_frequency = 2.0 * std::numbers::pi * s.frequency_hz;
  const double phase = angular_frequency * t_s + s.phase_rad;
  const double omega = angular_frequency * s.amplitude_rad * std::cos(phase);
  return {s.amplitude_rad * std::sin(phase), omega, omega > 0.0 ? s.phi_up_rad : s.phi_down_rad};
}

// Mean |ω| over a stroke, 4 Θ f (the paper's 62.8 rad/s for ±90° at 10 Hz, §4).
inline double mean_angular_speed_rad_s(const StrokeParams& s) {
  return 4.0 * s.amplitude_rad * s.frequency_hz;
}

}  // namespace papilio::physics
