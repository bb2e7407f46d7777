#include "physics/simulation.h"

#include <cmath>
#include <limits>

namespace papilio::physics {

NonFiniteStateError::NonFiniteStateError(std::int64_t step, double t)
    : std::runtime_error("the flight state became non-finite at step " + std::to_string(step) +
                         " (t = " + std::to_string(t) +
                         " s); the parameters drive the model out of range"),
      step_index(step),
      t_s(t) {}

std::int64_t step_count(const SimulationParams& s) {
  return static_cast<std::int64_t>(std::llround(s.duration_s / s.time_step_s));
}

std::vector<TrajectorySample> record_flight(const FlightModel& m, std::int64_t stride) {
  const std::int64_t n = step_count(m.params.simulation);
  std::vector<TrajectorySample> out;
  out.reserve(static_cast<std::size_t>(n / stride + 2));
  run_flight(m, [&](std::int64_t i, double t, const State& x) {
    if (i % stride == 0 || i == n) out.push_back({t, x, forces_at(m, t, x)});
  });
  return out;
}

FlightSummary summarize_flight(const FlightModel& m) {
  FlightSummary s;
  const std::int64_t n = step_count(m.params.simulation);
  const std::int64_t half = n / 2;
  State at_half{};
  double t_half = 0;
  s.min_y_m = std::numeric_limits<double>::infinity();
  s.max_y_m = -std::numeric_limits<double>::infinity();
  s.final_state = run_flight(m, [&](std::int64_t i, double t, const State& x) {
    if (i == half) {
      at_half = x;
      t_half = t;
    }
    if (x.y_m < s.min_y_m) {
      s.min_y_m = x.y_m;
      s.min_y_time_s = t;
    }
    if (x.y_m > s.max_y_m) s.max_y_m = x.y_m;
  });
  s.steps = n;
  s.final_t_s = static_cast<double>(n) * m.params.simulation.time_step_s;
  // Mean of a rate over [T/2, T] is the displacement over the interval's length.
  const double span = s.final_t_s - t_half;
  s.mean_forward_speed_m_s = (s.final_state.z_m - at_half.z_m) / span;
  s.mean_climb_rate_m_s = (s.final_state.y_m - at_half.y_m) / span;
  return s;
}

}  // namespace papilio::physics
