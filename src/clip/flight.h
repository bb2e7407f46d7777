#pragma once
// The flight a command shows: the paper's (from the scene's stroke), or a
// control schedule replayed open loop (--controls, MODEL.md §8).

#include <memory>
#include <optional>
#include <string>

#include "clip/bound_model.h"
#include "clip/scene_set.h"
#include "io/scene/scene_config.h"
#include "physics/flight.h"
#include "plan/clearance.h"
#include "plan/plan_report.h"
#include "plan/planner.h"
#include "plan/route.h"
#include "world/solid_world.h"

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
  double planning_s = 0;                           // wall-clock time of the search
  std::shared_ptr<const world::SolidWorld> world;  // the set and the ground it kept clear of
  double reach_m = 0;                              // butterfly_reach_m of the model flown
  // `path` is route.path: the user's, with routed points round the set.
  plan::RoutedPath route;
  plan::PlanReport report;  // how the planned flight flies `path` (plan/plan_report.h)
};

// How far the butterfly reaches from its body centre (plan/clearance.h): the
// wing disc's rim, hinge offset + L (`flight`'s wing length), or the body's
// farthest vertex, whichever is further.
double butterfly_reach_m(const BoundModel& bound, const physics::FlightParams& flight);
// The same for one binding of `model` drawn `scale` times its size, whose
// wings span wing_length_m (a flock member's, an instance's own model's).
double butterfly_reach_m(const scene::Model& model, const scene::ModelBinding& binding,
                         double wing_length_m, double scale);

// The scene's [path] with its guide file's keys read in (InputError naming the
// file when it is bad).
plan::PathSpec scene_path_spec(const io::SceneConfig& scene);

// Plans the scene's [path], reading its guide file first if it names one
// (InputError when it has none, or asks too much, or the guide is bad). A
// waypoint or guide key the butterfly cannot be at clear of the set and the
// ground, and a planned flight that comes nearer to them than
// path.clearance_m on any RK4 step, are InputErrors too (plan/clearance.h).
// Progress of the search on stderr unless quiet. `set` (when given) is the
// scene's set, already loaded; otherwise it is read here.
PlannedFlight plan_scene_flight(const io::SceneConfig& scene, const BoundModel* bound = nullptr,
                                bool quiet = true, const SceneSet* set = nullptr);

// controls_file given: that schedule. Otherwise a scene with a [path] is planned
// first, and a scene without one is the paper's flight. Otherwise the schedule, checked
// against the scene's stroke and time step (InputError naming the file).
// A planned flight that misses a waypoint, or strays from a guide, by more
// than 5 cm is an InputError naming it, unless allow_misses.
physics::FlightModel flight_for(const io::SceneConfig& scene, const std::string& controls_file,
                                const BoundModel* bound = nullptr, bool quiet = true,
                                bool allow_misses = false, const SceneSet* set = nullptr);

// Where a flight not planned here (--controls, or the paper's) first meets
// the scene's set or ground (its extent touches a surface): it is still the
// model's flight, so this is reported, not refused. `text` says it for a
// message; empty when it never does.
struct FlightContact {
  std::optional<plan::SurfaceContact> contact;
  std::string text;
};
FlightContact flight_contact(const io::SceneConfig& scene, const physics::FlightModel& flight,
                             const BoundModel* bound = nullptr, const SceneSet* set = nullptr);

// "papilio: warning: " and a contact's text on stderr; nothing for an empty text.
void warn_of_contact(const std::string& text);

// InputError naming the first waypoint `report` has missed by more than 5 cm,
// or, for a guide, the time the flight strays from it furthest, past 5 cm.
// `who` (a flock member's or instance's name, when given) leads the message.
void check_plan_misses(const plan::PathSpec& path, const plan::PlanReport& report,
                       const std::string& who = "");

}  // namespace papilio::clip
