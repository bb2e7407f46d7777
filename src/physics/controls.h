#pragma once
// The control inputs of MODEL.md §8: one tilt φ and one bank β per half-stroke.
// A half-stroke runs between two stroke reversals (ω = 0 at t = (2k+1)/(4f));
// half-stroke 0 is the partial upstroke [0, 1/(4f)), even ones are upstrokes.
// The paper's flight is φ_up, φ_down, φ_up, ... with β = 0.

#include <cmath>
#include <cstdint>
#include <vector>

#include "physics/params.h"

namespace papilio::physics {

// Degrees are the canonical values: a schedule file holds them, and reading
// back what was written gives the same radians (deg_to_rad of the same double).
struct HalfStrokeControl {
  double phi_deg = 0;
  double bank_deg = 0;  // positive rolls the left wing down and turns the flight left
};

struct ControlSchedule {
  std::vector<HalfStrokeControl> half_strokes;  // [k] is half-stroke k, from t = 0
  double end_s = 0;                             // the flight's end (the last row's t_end)
};

// Bounds a schedule's values are checked against where they are read.
// φ past ±90° pitches the body beyond vertical: hover needs about 90° ± 10° (§8).
inline constexpr double kMaxAbsPhiDeg = 180.0;
// At 90° of bank the wings hold no weight at all; beyond it they pull down.
inline constexpr double kMaxAbsBankDeg = 89.0;

// A stroke with a phase runs ahead of the paper's by lead = phase / (2π f): its
// time t is the paper's t + lead. Its half-strokes are the paper's from the
// upstroke at or before the lead on, so even ones stay upstrokes; half-stroke 0
// is then empty when the lead falls in a downstroke (the flight starts in the
// downstroke, half-stroke 1). With phase 0 every time below is the paper's bit
// for bit.
inline double stroke_lead_s(const StrokeParams& s) {
  return s.phase_rad / (2.0 * 3.14159265358979323846 * s.frequency_hz);
}
// The paper's index of this stroke's half-stroke 0 (even).
inline std::int64_t first_paper_half_stroke(const StrokeParams& s) {
  if (s.phase_rad == 0.0) return 0;
  const auto k =
      static_cast<std::int64_t>(std::floor((4.0 * s.frequency_hz * stroke_lead_s(s) + 1.0) / 2.0));
  return k - ((k % 2 + 2) % 2);  // even, at or below k (also for a negative phase)
}

// Start and end time of half-stroke k at stroke frequency f.
inline double half_stroke_end_s(const StrokeParams& s, std::int64_t k) {
  if (s.phase_rad == 0.0) return static_cast<double>(2 * k + 1) / (4.0 * s.frequency_hz);
  const std::int64_t paper_k = k + first_paper_half_stroke(s);
  const double end =
      static_cast<double>(2 * paper_k + 1) / (4.0 * s.frequency_hz) - stroke_lead_s(s);
  return end > 0.0 ? end : 0.0;
}
inline double half_stroke_start_s(const StrokeParams& s, std::int64_t k) {
  if (k == 0) return 0.0;
  if (s.phase_rad == 0.0) return static_cast<double>(2 * k - 1) / (4.0 * s.frequency_hz);
  return half_stroke_end_s(s, k - 1);
}

// The half-stroke containing t, on the side of the reversal that the stroke's
// own sign says (upstroke when omega_up): at a reversal instant the physics'
// ω > 0 test and the clock may disagree by a rounding, and the physics wins.
inline std::int64_t half_stroke_index(const StrokeParams& s, double t_s, bool omega_up) {
  const std::int64_t first = first_paper_half_stroke(s);
  const double paper_t = s.phase_rad == 0.0 ? t_s : t_s + stroke_lead_s(s);
  const double half = (4.0 * s.frequency_hz * paper_t + 1.0) / 2.0;  // paper k + fraction
  auto k = static_cast<std::int64_t>(std::floor(half));
  if ((k % 2 == 0) != omega_up) k += (half - static_cast<double>(k) < 0.5) ? -1 : 1;
  k -= first;
  return k < 0 ? 0 : k;
}

// Number of half-strokes that cover [0, duration_s] (the last may be partial).
std::int64_t half_stroke_count(const StrokeParams& s, double duration_s);

// The paper's two-valued schedule (φ_up, φ_down, β = 0) for the whole flight.
ControlSchedule constant_schedule(const StrokeParams& s, double phi_up_deg, double phi_down_deg,
                                  double duration_s);

}  // namespace papilio::physics
