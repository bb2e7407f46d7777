#pragma once
// The flight a command shows: the paper's (from the scene's stroke), or a
// control schedule replayed open loop (--controls, MODEL.md §8).

#include <string>

#include "clip/bound_model.h"
#include "io/scene/scene_config.h"
#include "physics/flight.h"
#include "plan/plan_report.h"
#include "plan/planner.h"

namespace papilio::clip {

// The scene's flight parameters with its wind file's series read in
// (InputError naming the file when it is bad). With wing_shape = "mesh" the
// model's wings are measured: `bound`'s, when the caller has loaded it.
physics::FlightParams scene_flight_params(const io::SceneConfig& scene,
                                          const BoundModel* bound = nullptr);

struct PlannedFlight {
  physics::FlightParams flight;  // scene_flight_params(scene)
  plan::PathSpec path;           // the scene's, with a guide file's keys read in
  plan::Plan plan;
  double planning_s = 0;  // wall-clock time of the search
};

// The scene's [path] with its guide file's keys read in (InputError naming the
// file when it is bad).
plan::PathSpec scene_path_spec(const io::SceneConfig& scene);

// Plans the scene's [path], reading its guide file first if it names one
// (InputError when it has none, or asks too much, or the guide is bad).
// Progress of the search on stderr unless quiet.
PlannedFlight plan_scene_flight(const io::SceneConfig& scene, const BoundModel* bound = nullptr,
                                bool quiet = true);

// controls_file given: that schedule. Otherwise a scene with a [path] is planned
// first, and a scene without one is the paper's flight. Otherwise the schedule, checked
// against the scene's stroke and time step (InputError naming the file).
// A planned flight that misses a waypoint, or strays from a guide, by more
// than 5 cm is an InputError naming it, unless allow_misses.
physics::FlightModel flight_for(const io::SceneConfig& scene, const std::string& controls_file,
                                const BoundModel* bound = nullptr, bool quiet = true,
                                bool allow_misses = false);

// InputError naming the first waypoint `report` has missed by more than 5 cm,
// or, for a guide, the time the flight strays from it furthest, past 5 cm.
// `who` (a flock member's or instance's name, when given) leads the message.
void check_plan_misses(const plan::PathSpec& path, const plan::PlanReport& report,
                       const std::string& who = "");

}  // namespace papilio::clip
