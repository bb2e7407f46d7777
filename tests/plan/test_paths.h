#pragma once
// Paths the planner tests fly, shared so each is written once.

#include <cmath>

#include "plan/path.h"

namespace papilio::plan::test_paths {

constexpr double kPi = 3.141592653589793;

inline Waypoint at(double x, double y, double z, double hover_s = 0) {
  Waypoint w;
  w.position_m = {x, y, z};
  w.hover_s = hover_s;
  return w;
}

// Straight 4 m at height y, a quarter circle of radius 3 m to the left
// (centre at x = 3, z = 4) with a waypoint every 15°, then straight on to
// x = exit_x.
inline PathSpec quarter_turn(double y = 0, double exit_x = 7) {
  PathSpec path;
  path.waypoints.push_back(at(0, y, 4));
  for (int deg = 15; deg < 90; deg += 15) {
    const double a = deg * kPi / 180;
    path.waypoints.push_back(at(3 - 3 * std::cos(a), y, 4 + 3 * std::sin(a)));
  }
  path.waypoints.push_back(at(3, y, 7));
  path.waypoints.push_back(at(exit_x, y, 7));
  return path;
}

}  // namespace papilio::plan::test_paths
