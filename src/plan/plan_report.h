#pragma once
// How well a planned flight flies its path, measured on the replay of its
// schedule (so the figures are the flight a render shows, not the planner's guess).

#include <vector>

#include "physics/simulation.h"
#include "plan/clearance.h"
#include "plan/path.h"
#include "plan/reference_path.h"

namespace papilio::plan {

struct WaypointResult {
  double reached_s = 0;  // closest approach of the body centre (or time_s when given)
  double miss_m = 0;     // distance there
  // Over a hover: the largest distance of the beat-averaged body centre from the
  // point, for every beat window inside the hover (negative: no hover).
  double hover_max_deviation_m = -1;
};

struct PlanReport {
  std::vector<WaypointResult> waypoints;
  // Beat-averaged body centre against the path's curve, every 10 ms of the flight.
  double mean_deviation_m = 0;
  double rms_deviation_m = 0;
  double max_deviation_m = 0;
  double max_deviation_s = 0;  // when the largest is
  // The same centre against where the reference is at that time (a guide's keys
  // are timed, so are waypoints with time_s): how far behind or ahead it flies.
  double mean_time_error_m = 0;
  double max_time_error_m = 0;
  double max_bank_deg = 0;
};

// `watch` (when given) sees every step of the replay on the way.
PlanReport evaluate_plan(const physics::FlightModel& replay, const PathSpec& path,
                         const ReferencePath& reference, const physics::State& start = {},
                         ContactWatch* watch = nullptr);

// The body centre of a flight, sampled at a constant interval from t = 0
// (the last sample may be nearer).
struct FlownPositions {
  std::vector<double> t_s;
  std::vector<glm::dvec3> body_m;
};

// evaluate_plan of `replay` already flown (every ~1 ms): the group planner
// has sampled its members to keep them apart.
PlanReport evaluate_flown(const physics::FlightModel& replay, const FlownPositions& flown,
                          const PathSpec& path, const ReferencePath& reference);

// The body centre averaged over one stroke period centred on each recorded sample
// (samples at a constant interval); near the ends the window is cut to fit.
std::vector<glm::dvec3> beat_averaged_positions(const std::vector<physics::TrajectorySample>& s,
                                                double period_s);
std::vector<glm::dvec3> beat_averaged_positions(const std::vector<glm::dvec3>& body_m,
                                                double interval_s, double period_s);

}  // namespace papilio::plan
