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

namespace {

// FlightSummary's figures, gathered from run_flight's observer calls.
class SummaryBuilder {
 public:
  explicit SummaryBuilder(const FlightModel& m)
      : steps_(step_count(m.params.simulation)), h_(m.params.simulation.time_step_s) {
    s_.min_y_m = std::numeric_limits<double>::infinity();
    s_.max_y_m = -std::numeric_limits<double>::infinity();
  }

  void observe(std::int64_t i, double t, const State& x) {
    if (i == steps_ / 2) {
      at_half_ = x;
      t_half_ = t;
    }
    if (x.y_m < s_.min_y_m) {
      s_.min_y_m = x.y_m;
      s_.min_y_time_s = t;
    }
    if (x.y_m > s_.max_y_m) s_.max_y_m = x.y_m;
  }

  FlightSummary finish(const State& final_state) {
    s_.final_state = final_state;
    s_.steps = steps_;
    s_.final_t_s = static_cast<double>(steps_) * h_;
    // Mean of a rate over [T/2, T] is the displacement over the interval's length.
    const double span = s_.final_t_s - t_half_;
    s_.mean_forward_speed_m_s = (final_state.z_m - at_half_.z_m) / span;
    s_.mean_climb_rate_m_s = (final_state.y_m - at_half_.y_m) / span;
    return s_;
  }

 private:
  std::int64_t steps_;
  double h_;
  FlightSummary s_;
  State at_half_{};
  double t_half_ = 0;
};

}  // namespace

RecordedFlight record_and_summarize_flight(const FlightModel& m, std::int64_t stride,
                                           const State& start) {
  const std::int64_t n = step_count(m.params.simulation);
  RecordedFlight r;
  r.samples.reserve(static_cast<std::size_t>(n / stride + 2));
  SummaryBuilder summary(m);
  const State end = run_flight(
      m,
      [&](std::int64_t i, double t, const State& x) {
        summary.observe(i, t, x);
        if (i % stride == 0 || i == n) r.samples.push_back({t, x, forces_at(m, t, x)});
      },
      start);
  r.summary = summary.finish(end);
  return r;
}

std::vector<TrajectorySample> record_flight(const FlightModel& m, std::int64_t stride,
                                            const State& start) {
  return record_and_summarize_flight(m, stride, start).samples;
}

FlightSummary summarize_flight(const FlightModel& m, const State& start,
                               const StateObserver& also) {
  SummaryBuilder summary(m);
  const State end = run_flight(
      m,
      [&](std::int64_t i, double t, const State& x) {
        summary.observe(i, t, x);
        if (also) also(t, x);
      },
      start);
  return summary.finish(end);
}

}  // namespace papilio::physics
