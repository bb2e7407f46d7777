#pragma once
// Smooth curves through given points: natural cubic splines. They are C2, so a
// path's curvature, and with it the bank of a coordinated turn
// (tan β = v² κ / g), changes continuously through every point; a Catmull-Rom
// curve is only C1, and with sparse points bends sharply at them.

#include <vector>

#include <glm/glm.hpp>

namespace papilio::plan {

// The natural cubic spline (no second derivative at either end) through
// points[i] at knots[i], knots strictly increasing, at least two points.
class CubicSpline {
 public:
  CubicSpline(std::vector<double> knots, std::vector<glm::dvec3> points);
  // At u (clamped to the knots' range); exactly points[i] at knots[i].
  glm::dvec3 at(double u) const;

 private:
  std::vector<double> knot_;
  std::vector<glm::dvec3> point_, second_;
};

// A path's curve through its waypoints: the spline on chord length, with
// samples_per_leg points on each leg after the first point (the leg's end
// included): 1 + (points.size() - 1) * samples_per_leg samples, the last of each
// leg the waypoint itself.
std::vector<glm::dvec3> sample_smooth_curve(const std::vector<glm::dvec3>& points,
                                            int samples_per_leg);

}  // namespace papilio::plan
