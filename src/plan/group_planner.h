#pragma once
// Planning a group (MODEL.md §8 "group flight", docs/flocks.md): every member
// with a path is planned as plan_flight plans one butterfly; members without
// one fly their own cruise. Then they are kept apart, in order: member k is
// checked against every member before it, and where it comes closer than the
// separation its reference is bent away from theirs (plan/separation.h) and it
// is planned again, bent again by what the flight still lacks, up to 6 times. A
// member with no path cannot be bent: two such that meet are an InputError.
// Members ahead in the order keep their paths; the later ones give way, as
// priority planning does.

#include <optional>
#include <string>
#include <vector>

#include "physics/flight.h"
#include "plan/clearance.h"
#include "plan/plan_report.h"
#include "plan/planner.h"

namespace papilio::plan {

struct GroupMember {
  std::string name;              // for messages
  physics::FlightParams params;  // without a path: its cruise, φ already trimmed
  physics::State start;          // at rest
  std::optional<PathSpec> path;  // waypoints where to be in the world
  // Set: the reference is timed by these, not the member's own (a shared path's
  // common limits, so every member flies it on one clock and keeps its offset).
  std::optional<FlightLimits> limits;
  // Members with the same clock (>= 0) fly one path shifted, timed by the same
  // limits: their paths end at the same time, found once.
  int clock = -1;
};

struct GroupPlanOptions {
  double separation_m = 0;                            // 0: no check, every member on its own
  std::string separation_key = "flock.separation_m";  // for messages
  PlanOptions plan;
  unsigned threads = 0;       // 0: one per core; the result is the same for any count
  ProgressCallback progress;  // hears of each member planned or flown (plan.progress is unused)
  // Also measure how each member with a path flies it (GroupPlan::reports):
  // one more run of its flight, unless it is kept apart.
  bool report = false;
  // Member k's world to keep clear of (empty, or a null world: none), watched
  // on every step of its planned flight (GroupPlan::contacts).
  std::vector<Clearance> clearances;
};

struct GroupPlan {
  std::vector<physics::FlightModel> flights;  // member k's flight, every one end_s long
  double end_s = 0;
  // The closest two body centres came, sampled every ~1 ms, when under the
  // separation + 1 m (+inf otherwise; NaN when not checked).
  double closest_m = 0;
  int bent = 0;  // members whose reference was bent to keep apart
  // With GroupPlanOptions::report, member k's evaluate_plan of its own path;
  // empty for a member with no path or one bent to give way (it leaves its
  // path on purpose).
  std::vector<std::optional<PlanReport>> reports;
  // With GroupPlanOptions::clearances, member k's first step nearer a surface
  // than its clearance, on the flight it flies in the end.
  std::vector<std::optional<SurfaceContact>> contacts;
};

// The common end: the latest path's end plus 0.3 s of settling, on a time
// step; `fallback_s` (the scene's duration) when no member has a path.
double group_end_s(const std::vector<GroupMember>& members, double fallback_s);

// InputError when keeping `count` members apart over end_s would hold more
// than 5e7 samples (1.2 GB); plan_group checks it too.
void check_group_size(std::size_t count, double end_s, double time_step_s,
                      const GroupPlanOptions& options);

// InputError naming the members, the time and the distance when they cannot be
// kept apart, or a member's path asks too much.
GroupPlan plan_group(const std::vector<GroupMember>& members, const GroupPlanOptions& options);

}  // namespace papilio::plan
