#pragma once
// What a clip shows (README "Flocks"): the scene's one butterfly, flown as
// flight_for() says, or its [flock], each member made, trimmed for level
// flight and baked on every core (physics/flock.h, scene/cast.h).

#include <string>

#include "anim/bake.h"
#include "io/scene/scene_config.h"
#include "physics/flight.h"
#include "scene/cast.h"

namespace papilio::cli {

// How many butterflies the scene places: its [[butterfly_instance]] tables,
// or flock.count; 0 for the one butterfly. cast_text names them for messages.
int cast_count(const io::SceneConfig& scene);
std::string cast_text(const io::SceneConfig& scene);

// InputError when the scene has both a [flock] and [[butterfly_instance]] tables.
void check_cast_choice(const io::SceneConfig& scene);

// The flight the clip's frames are counted on: the one butterfly's, or a
// flock's base (every member flies the scene's duration). A flock cruises:
// InputError for --controls or a [path] with one.
physics::FlightModel clip_flight(const io::SceneConfig& scene, const std::string& controls_file);

// InputError when a flock would fly more than 1e10 RK4 steps in all, or keep
// more than about 4 GB of baked poses (`poses_per_member` each).
void check_flock_size(const io::SceneConfig& scene, double poses_per_member);

// The cast over `options`' frames; `flight` is clip_flight()'s.
scene::Cast bake_cast(const io::SceneConfig& scene, const physics::FlightModel& flight,
                      const anim::BakeOptions& options);

}  // namespace papilio::cli
