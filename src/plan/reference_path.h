#pragma once
// The motion the planner tracks: a smooth curve through the waypoints
// (plan/smooth_curve.h), flown at a speed profile that keeps to the model's limits
// (plan/flight_limits.h), with the hovers held. Infeasible requests are InputError
// naming the waypoint and the limit.

#include <vector>

#include <glm/glm.hpp>

#include "plan/flight_limits.h"
#include "plan/path.h"

namespace papilio::plan {

struct ReferencePath {
  double dt_s = 0.005;
  std::vector<glm::dvec3> position_m;  // at t = i dt
  std::vector<glm::dvec3> velocity_m_s;
  std::vector<glm::dvec3> curve_m;  // the geometric curve, densely sampled
  std::vector<double> arrival_s;    // when the reference reaches each waypoint
  std::vector<double> departure_s;  // arrival plus the hover
  double end_s = 0;

  glm::dvec3 position_at(double t_s) const;
  glm::dvec3 velocity_at(double t_s) const;
};

// Samples past the last, on level at its last velocity's horizontal part (held
// where it ends at rest), until `until_s`: a group flies every member until
// the latest path's end.
void extend_reference(ReferencePath& reference, double until_s);

ReferencePath build_reference(const PathSpec& path, const glm::dvec3& start_m,
                              const FlightLimits& limits, double gravity_m_s2);

}  // namespace papilio::plan
