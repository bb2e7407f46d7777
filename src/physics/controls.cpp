#include "physics/controls.h"

namespace papilio::physics {

std::int64_t half_stroke_count(const StrokeParams& s, double duration_s) {
  // Half-stroke k ends at (2k+1)/(4f) on the paper's clock; the last one needed is
  // the first ending at or after the duration (a reversal a rounding past the
  // end does not open another).
  const double paper_end_s = s.phase_rad == 0.0 ? duration_s : duration_s + stroke_lead_s(s);
  const double k = (4.0 * s.frequency_hz * paper_end_s - 1.0) / 2.0;
  return static_cast<std::int64_t>(std::ceil(k - 1e-9)) + 1 - first_paper_half_stroke(s);
}

ControlSchedule constant_schedule(const StrokeParams& s, double phi_up_deg, double phi_down_deg,
                                  double duration_s) {
  ControlSchedule c;
  c.end_s = duration_s;
  const std::int64_t n = half_stroke_count(s, duration_s);
  c.half_strokes.reserve(static_cast<std::size_t>(n));
  for (std::int64_t k = 0; k < n; ++k)
    c.half_strokes.push_back({k % 2 == 0 ? phi_up_deg : phi_down_deg, 0.0});
  return c;
}

}  // namespace papilio::physics
