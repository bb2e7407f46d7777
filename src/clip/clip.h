#pragma once
// A scene's clip, ready to draw or export: what `render` and `export` both
// derive from a scene, by one sequence (prepare_clip), so the two line up by
// construction: the model, the flight, the clip's frames, the bake and the
// camera's frame settings.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "anim/bake.h"
#include "clip/bound_model.h"
#include "clip/frame_range.h"
#include "clip/scene_set.h"
#include "io/scene/scene_config.h"
#include "physics/flight.h"
#include "scene/cast.h"
#include "scene/frame_builder.h"

namespace papilio::clip {

// The frames a render asks for (a --frames list, or the whole clip), ascending,
// checked against the clip.
std::vector<std::int64_t> clip_frames(const io::SceneConfig& scene,
                                      const physics::FlightModel& flight,
                                      const std::optional<std::string>& frames);

// The one range an export keys (A-B without a step, or the whole clip), checked against the clip.
FrameRange clip_frame_range(const io::SceneConfig& scene, const physics::FlightModel& flight,
                            const std::optional<std::string>& frames);

// [render]'s timing and pose options for frames first..last.
anim::BakeOptions bake_options(const io::RenderConfig& render, std::int64_t first,
                               std::int64_t last);

// [camera] and [environment] with what [render], the stroke and the model
// imply (the cameras frame the model's own wingspan).
scene::FrameSettings frame_settings(const io::SceneConfig& scene, const BoundModel& model);

// What a command bounds once a clip's frames and model are known, before
// its cast is flown and baked (the draws of a frame, the keys of an export).
struct ClipOutline {
  const physics::FlightModel& flight;
  const std::vector<std::int64_t>& frames;
  const BoundModel& bound;
};

struct ClipRequest {
  std::string controls_file;          // a schedule to replay; empty: the scene's own flight
  std::optional<std::string> frames;  // --frames; none: the whole clip
  bool one_range = false;             // export: one A-B range keyed whole (no list, no step)
  bool motion_blur = true;            // false: each frame's own pose only (an export's keys)
  bool previous_frame = false;        // also bake the frame before each (Blender's Vector pass)
  bool next_frame = false;            // and the one after (the motion passes)
  bool quiet = true;                  // false: each long phase's progress on stderr
  bool allow_misses = false;          // a planned [path] may miss a waypoint by more than 5 cm
  bool with_set = false;              // render: the [set] read to be drawn (Clip::set)
  // A flight cache to take the cast from (clip/cast_cache.h), checked
  // against this run's scene as `source` gave it: nothing planned or flown.
  std::filesystem::path cache_file;
  std::vector<std::string> source_overrides;      // SceneSource::overrides
  std::string source_scene_file;                  // SceneSource::scene_file
  std::function<void(const ClipOutline&)> check;  // may be empty
};

struct Clip {
  physics::FlightModel flight;
  std::vector<std::int64_t> frames;  // the frames asked for, ascending
  BoundModel bound;
  // The poses of the frames' span, and of the neighbours asked for where the
  // clip has them; each is checked against the camera.
  scene::Cast cast;
  scene::FrameSettings settings;  // frame_settings(): a camera file is read once
  SceneSet set;                   // request.with_set: the scene's [set] (none: no pieces)
};

// The frames a request asks of a clip of `count` frames: one A-B range (an
// export's) or a list, checked against the clip.
std::vector<std::int64_t> frames_asked(const ClipRequest& request, std::int64_t count);

// The frames baked: the span of those asked, and the neighbours the request
// asks for where the clip has them.
std::pair<std::int64_t, std::int64_t> baked_span(const ClipRequest& request,
                                                 const std::vector<std::int64_t>& frames,
                                                 std::int64_t count);

// A clip whose cast is baked: its own models bound, the frame settings, the
// camera checked on every frame it will be aimed at, and the set kept when
// the request wants it drawn.
void finish_clip(const io::SceneConfig& scene, const ClipRequest& request, SceneSet set,
                 Clip& clip);

// The model, then the flight (planned, replayed or a flock's), the frames
// checked against it, request.check, the cast baked and the camera checked
// on every frame it will be aimed at. InputError for anything a user gave
// wrong, before the cast is flown.
Clip prepare_clip(const io::SceneConfig& scene, const ClipRequest& request);

}  // namespace papilio::clip
