#pragma once
// Running a whole flight: a fixed number of RK4 steps from rest (MODEL.md §6).

#include <algorithm>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "base/stop_request.h"
#include "physics/flight.h"
#include "physics/planar_flight.h"

namespace papilio::physics {

// Thrown when the state stops being finite; names the step so a user can find it.
class NonFiniteStateError : public std::runtime_error {
 public:
  NonFiniteStateError(std::int64_t step_index, double t_s);
  std::int64_t step_index;
  double t_s;
};

// Number of steps of h in the duration; the caller validates divisibility.
std::int64_t step_count(const SimulationParams& s);

// The loop of run_flight in the state type Integrated (State, or PlanarState
// for a planar flight); the observer always sees a State.
template <typename Integrated, typename Observer>
State run_flight_as(const FlightModel& m, Observer&& observer, const State& start = State{},
                    std::int64_t last_step = -1) {
  const std::int64_t whole = step_count(m.params.simulation);
  const std::int64_t n = last_step < 0 ? whole : std::min(last_step, whole);
  const double h = m.params.simulation.time_step_s;
  Integrated x{};
  if constexpr (std::is_same_v<Integrated, State>)
    x = start;
  else
    x = to_planar(start);
  // A planar flight keeps the start's x (is_planar: nothing moves it).
  auto as_state = [x_m = start.x_m](const Integrated& s) {
    if constexpr (std::is_same_v<Integrated, State>) {
      return s;
    } else {
      State full = to_state(s);
      full.x_m = x_m;
      return full;
    }
  };
  observer(std::int64_t{0}, 0.0, as_state(x));
  // t from the index, not by accumulation, so step k is at exactly k h; the end
  // of one step is the start of the next, so its stroke is computed once.
  const StrokeTable* table = m.stroke_table && stroke_table_fits(*m.stroke_table, m.params, n)
                                 ? m.stroke_table.get()
                                 : nullptr;
  StrokeKinematics at_start =
      table ? kinematics_from(m, 0.0, table->at_step[0]) : kinematics_at(m, 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    if ((i & 0xFFF) == 0) throw_if_stop_requested();  // every 4096 steps: ~0.3 ms
    const double t = static_cast<double>(i) * h;
    const double t_end = static_cast<double>(i + 1) * h;
    const auto k = static_cast<std::size_t>(i);
    const StrokeKinematics at_end =
        table ? kinematics_from(m, t_end, table->at_step[k + 1]) : kinematics_at(m, t_end);
    const StrokeKinematics at_mid =
        table ? kinematics_from(m, t + 0.5 * h, table->at_mid[k]) : kinematics_at(m, t + 0.5 * h);
    x = step_with(m, at_start, at_mid, at_end, h, x);
    at_start = at_end;
    const State full = as_state(x);
    if (!is_finite(full)) throw NonFiniteStateError(i + 1, static_cast<double>(i + 1) * h);
    observer(i + 1, static_cast<double>(i + 1) * h, full);
  }
  return as_state(x);
}

// Calls observer(step_index, t_s, state) for the initial state (by default
// rest at the origin) and after each step, up to `last_step` (-1: the whole
// run). The steps flown are the same whether the run goes on or not.
template <typename Observer>
State run_flight(const FlightModel& m, Observer&& observer, const State& start = State{},
                 std::int64_t last_step = -1) {
  if (is_planar(m, start)) return run_flight_as<PlanarState>(m, observer, start, last_step);
  return run_flight_as<State>(m, observer, start, last_step);
}

struct TrajectorySample {
  double t_s = 0;
  State state;
  ForceSample forces;
};

// Every stride-th step of the run (and always the last), with the forces at each.
std::vector<TrajectorySample> record_flight(const FlightModel& m, std::int64_t stride = 1,
                                            const State& start = State{});

struct FlightSummary {
  double mean_forward_speed_m_s = 0;  // over the second half of the run
  double mean_climb_rate_m_s = 0;     // over the second half of the run
  double min_y_m = 0;
  double min_y_time_s = 0;
  double max_y_m = 0;
  State final_state;
  double final_t_s = 0;
  std::int64_t steps = 0;
};

// What rides along a run made for something else (a watch on the body):
// called at every step, the initial state included.
using StateObserver = std::function<void(double t_s, const State& x)>;

FlightSummary summarize_flight(const FlightModel& m, const State& start = State{},
                               const StateObserver& also = {});

// One run gives both the recorded steps and the summary.
struct RecordedFlight {
  std::vector<TrajectorySample> samples;
  FlightSummary summary;
};
RecordedFlight record_and_summarize_flight(const FlightModel& m, std::int64_t stride = 1,
                                           const State& start = State{});

}  // namespace papilio::physics
