#pragma once
// The flight planner (MODEL.md §8, docs/planner.md): chooses one
// (φ_up, φ_down, β) per wing beat so that the model's own motion follows the
// reference path. It only chooses controls: the flight is what §1-6 and the 3D
// extension integrate for them, and replaying the schedule gives the same numbers.
//
// How: receding horizon over two beats. At each beat boundary, from the exact
// state, Levenberg-Marquardt on finite differences fits the next two beats' φ
// so that each beat's mean position and mean velocity, vertical and along the
// track, match the reference at the beat's middle (a beat does not depend on
// where it starts, PLANNING-NOTES.md, so the search is small), with a pull
// toward the previous beat's φ for a smooth schedule. The bank is a coordinated
// turn for the path's lateral acceleration plus a damped pull onto the path,
// held from each downstroke through the next upstroke (docs/flight-model-3d.md,
// "Planning a turn"). Candidates are integrated with a coarser RK4 step (40 per
// half-stroke); only the first beat is kept and is then integrated at the
// scene's own step, so the next search starts from the state the replay will have.

#include <cstdint>

#include "base/progress_callback.h"
#include "physics/controls.h"
#include "physics/flight.h"
#include "plan/path.h"
#include "plan/reference_path.h"

namespace papilio::plan {

struct PlanOptions {
  int coarse_steps_per_half_stroke = 40;
  int max_iterations = 8;
  double end_s = 0;  // fly at least this long (a group's common end); else the path's end + 0.3 s
  ProgressCallback progress;  // hears of each wing beat planned (of them all)
};

struct Plan {
  physics::ControlSchedule schedule;
  ReferencePath reference;
  FlightLimits limits;
  std::int64_t half_strokes_simulated = 0;  // by the search, coarse and fine
};

// From `start` (at rest; by default the origin) through the path's waypoints,
// which are where to be in the world. InputError when the path asks for more
// than the model can fly (naming the waypoint and the limit).
Plan plan_flight(const physics::FlightParams& params, const PathSpec& path,
                 const PlanOptions& options = {}, const physics::State& start = {});

// The same search along `plan.reference` as it stands (a group's, bent away
// from its neighbours, plan/group_planner.h): sets plan.schedule.
void plan_along_reference(const physics::FlightParams& params, bool planar,
                          const PlanOptions& options, const physics::State& start, Plan& plan);

// A path flown without bank stays exactly in its start's y-z plane.
bool planar_path(const physics::FlightParams& params, const PathSpec& path,
                 const physics::State& start);

}  // namespace papilio::plan
