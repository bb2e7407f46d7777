#pragma once
// The curve a path's waypoints make: a cubic spline through them, parametrized
// by chord length, with natural ends (no curvature at the first and last
// point). It is C2, so its curvature, and with it the bank of a coordinated
// turn (tan β = v² κ / g), changes continuously through every waypoint; a
// Catmull-Rom curve is only C1, and with sparse points bends sharply at them.

#include <vector>

#include <glm/glm.hpp>

namespace papilio::plan {

// samples_per_leg points on each leg between consecutive points (the leg's end
// included), after the first point: points.size() > 1 gives
// 1 + (points.size() - 1) * samples_per_leg samples, the last of each leg the
// waypoint itself.
std::vector<glm::dvec3> sample_smooth_curve(const std::vector<glm::dvec3>& points,
                                            int samples_per_leg);

}  // namespace papilio::plan
