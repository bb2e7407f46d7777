#pragma once
// A path to fly (the scene's [path], docs/planner.md): waypoints with
// optional timing, speed and hover, or a guide's timed keys. Plain data; the
// planner reads it.

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace papilio::plan {

struct Waypoint {
  glm::dvec3 position_m{0.0};       // x (left), y (up), z (forward), MODEL.md's axes
  std::optional<double> time_s;     // when to be there
  std::optional<double> speed_m_s;  // speed through the point
  double hover_s = 0;               // hold here this long (the last one: a landing spot)
  // Added by the router round the set (plan/route.h), not the user's: not
  // held to the 5 cm, and numbered by the user's waypoint before it.
  bool routed = false;
};

// The user's number (1-based) of waypoint k, not counting routed points: a
// routed point has its user waypoint before it's number (0 before the first).
inline int user_waypoint_number(const std::vector<Waypoint>& w, std::size_t k) {
  int n = 0;
  for (std::size_t i = 0; i <= k && i < w.size(); ++i)
    if (!w[i].routed) ++n;
  return n;
}

// A guide: where to be when, as a DCC tool keys it (docs/planner.md).
struct GuideKey {
  double t_s = 0;
  glm::dvec3 position_m{0.0};
};

// Either waypoints or a guide.
struct PathSpec {
  std::vector<Waypoint> waypoints;
  std::vector<GuideKey> guide;    // times increasing, the first at the flight's start
  double cruise_speed_m_s = 2.0;  // between waypoints that set no speed or time
  // Kept between the butterfly's extent and any surface, the ground's and the
  // set's (docs/set.md).
  double clearance_m = 0.01;
  std::string source = "[path]";  // where the path came from, for messages
};

// Bounds checked where a path is read: a 20 s flight has tens of waypoints.
inline constexpr std::size_t kMaxWaypoints = 10'000;
inline constexpr std::size_t kMaxGuideKeys = 1'000'000;  // an hour keyed at 240 fps
inline constexpr double kMaxPathDurationS = 3600;

}  // namespace papilio::plan
