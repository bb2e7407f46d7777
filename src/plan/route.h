#pragma once
// Routing a path round the set (issue "A world to fly in" §3, docs/set.md):
// a leg whose curve would come nearer a surface than the butterfly's reach,
// its clearance and a margin for the tracker is searched again through free
// space, A* on a lazily evaluated grid, the found cells shortened by line
// of sight to a few corners, and those corners put into the path as routed
// waypoints, so the reference curve the tracker follows passes clear. The
// planned flight is still checked on every RK4 step afterwards.

#include <optional>

#include "physics/params.h"
#include "plan/clearance.h"
#include "plan/path.h"
#include "plan/plan_report.h"
#include "plan/planner.h"

namespace papilio::plan {

struct RoutedPath {
  PathSpec path;                 // the user's waypoints with routed ones between
  double route_length_m = 0;     // of the curve through them
  double straight_length_m = 0;  // of the curve through the user's waypoints alone
  int legs_routed = 0;
};

// `margin_m`: kept beyond the reach and the clearance while searching, for
// what the tracker strays from the curve. InputError naming the leg and
// where it is blocked when no route is found within the search's bounds.
RoutedPath route_path(const PathSpec& path, const glm::dvec3& start, const Clearance& clear,
                      double margin_m);

struct RoutedPlan {
  RoutedPath route;
  Plan plan;
  PlanReport report;                      // evaluate_plan of the flight planned
  std::optional<SurfaceContact> contact;  // set: no margin gave a flight clear on every step
};

// Routes `path` (from rest at the origin) with a margin of 3 cm, plans it and
// checks the flight on every RK4 step; while it still comes too near, again
// with 6 and 12 cm. A guide is planned once, as it is: it is followed, not bent.
RoutedPlan plan_clear_of_world(const physics::FlightParams& params, const PathSpec& path,
                               const Clearance& clear, const PlanOptions& options);

}  // namespace papilio::plan
