#pragma once
// What a clip shows (docs/flocks.md): the scene's one butterfly, flown as
// flight_for() says, or its [flock], each member made, trimmed for level
// flight and baked on every core (physics/flock.h, scene/cast.h).

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "anim/bake.h"
#include "clip/bound_model.h"
#include "clip/scene_set.h"
#include "io/scene/scene_config.h"
#include "physics/flight.h"
#include "plan/group_planner.h"
#include "scene/cast.h"
#include "world/solid_world.h"

namespace papilio::clip {

// How many butterflies the scene places: its [[butterfly_instance]] tables,
// or flock.count; 0 for the one butterfly. cast_text names them for messages.
int cast_count(const io::SceneConfig& scene);
std::string cast_text(const io::SceneConfig& scene);

// A flock member's name: flock_0007 (node, .chan file and matte names).
std::string flock_member_name(std::size_t k);

// InputError when the scene has both a [flock] and [[butterfly_instance]] tables.
void check_cast_choice(const io::SceneConfig& scene);

// What a flock or the instances are set up from, made once per command: the
// base parameters, the members not yet trimmed or planned (cast_members; on a
// shared path, timed by the common limits) and when the last one ends.
// `bound` (when given) is the clip's model, whose wings wing_shape = "mesh" measures.
struct CastSetup {
  physics::FlightParams base;  // scene_flight_params(scene)
  std::vector<plan::GroupMember> members;
  std::vector<double> scales;  // each member's size
  double end_s = 0;            // plan::group_end_s(members, the scene's duration)
  bool allow_misses = false;   // a planned member may miss its waypoints (fly_cast)
  // The set and the ground every member is kept clear of, and how far each
  // member reaches: its own model's and wings', at its size.
  std::shared_ptr<const world::SolidWorld> world;
  std::vector<double> reach_m;  // each member's (clip::butterfly_reach_m)
};
// `set` (when given): the scene's set, already loaded, for the world.
CastSetup set_up_cast(const io::SceneConfig& scene, const BoundModel* bound = nullptr,
                      const SceneSet* set = nullptr);

// The flight the clip's frames are counted on: the one butterfly's, or a
// flock's base, flying the scene's duration or until the latest member's path
// ends (plan/group_planner.h). InputError for --controls with a flock. For a
// flock or instances, `cast` (when given) gets the set-up, for bake_cast and
// fly_cast to fly without making it again.
physics::FlightModel clip_flight(const io::SceneConfig& scene, const std::string& controls_file,
                                 const BoundModel* bound = nullptr,
                                 std::optional<CastSetup>* cast = nullptr, bool quiet = true,
                                 bool allow_misses = false, const SceneSet* set = nullptr);

// InputError when a flock would fly more than 1e10 RK4 steps in all, or keep
// more than about 4 GB of baked poses (`poses_per_member` each).
void check_flock_size(const io::SceneConfig& scene, double poses_per_member, double duration_s);

// Every butterfly the scene places, not yet trimmed or planned: a flock's
// members (each on the scene's [path] shifted by its start, when it has one),
// or the instances (on the shifted [path] with path = "scene", their own, or
// none). `scales` (when given) gets each one's size. InputError when an
// instance asks for a [path] the scene lacks, or the scene's is flown by none.
std::vector<plan::GroupMember> cast_members(const io::SceneConfig& scene,
                                            const physics::FlightParams& base,
                                            std::vector<double>* scales = nullptr,
                                            const BoundModel* bound = nullptr);

// Every member's flight: cruisers trimmed level; members on a path, or all
// when flock.separation_m > 0, planned as a group kept apart.
struct CastFlights {
  std::vector<plan::GroupMember> members;
  std::vector<double> scales;
  std::vector<physics::FlightModel> flights;
  double closest_m = std::numeric_limits<double>::quiet_NaN();  // plan::GroupPlan's
  int bent = 0;
};
// `setup`: set_up_cast(scene)'s, made now when not given.
// Progress of the trims and plans on stderr unless quiet.
CastFlights fly_cast(const io::SceneConfig& scene,
                     const std::optional<CastSetup>& setup = std::nullopt, bool quiet = true);

// The cast over `options`' frames; `flight` and `setup` are clip_flight()'s.
scene::Cast bake_cast(const io::SceneConfig& scene, const physics::FlightModel& flight,
                      const anim::BakeOptions& options,
                      const std::optional<CastSetup>& setup = std::nullopt, bool quiet = true);

}  // namespace papilio::clip
