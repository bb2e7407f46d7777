#include "clip/clip.h"

#include <algorithm>
#include <iostream>
#include <sstream>

#include "base/input_error.h"
#include "clip/cast.h"
#include "clip/cast_cache.h"
#include "clip/flight.h"
#include "io/model/camera_import.h"
#include "io/scene/scene_file.h"
#include "scene/camera_rig.h"
#include "scene/model_span.h"

namespace papilio::clip {
namespace {

// The clip's frame count, bounded in double before it becomes an integer.
std::int64_t clip_frame_count(const io::SceneConfig& scene, const physics::FlightModel& flight) {
  // The flight's own duration: a planned flight or group lasts as its path does.
  const double frames =
      flight.params.simulation.duration_s * scene.render.fps * scene.render.time_scale;
  if (!(frames <= io::kMaxClipFrames)) {
    std::ostringstream m;
    m << "the flight's duration (" << flight.params.simulation.duration_s
      << " s) x render.fps x render.time_scale = " << frames << " frames; a clip has at most "
      << io::kMaxClipFrames << " (lower --fps or --time-scale)";
    throw InputError(m.str());
  }
  return anim::frame_count(flight, scene.render.fps, scene.render.time_scale);
}

}  // namespace

namespace {

std::vector<std::int64_t> frames_in_count(const std::optional<std::string>& frames,
                                          std::int64_t count) {
  if (!frames) return whole_clip(0, count).frames();
  return frames_in_clip(parse_frame_list(*frames), 0, count);
}

FrameRange range_in_count(const std::optional<std::string>& frames, std::int64_t count) {
  if (frames &&
      (frames->find(',') != std::string::npos || frames->find(':') != std::string::npos)) {
    throw InputError("--frames " + *frames +
                     ": an export keys every frame of one range; give A-B (no list, no step)");
  }
  const FrameRange range = frames ? parse_frame_range(*frames) : whole_clip(0, count);
  check_within_clip(range, 0, count);
  return range;
}

}  // namespace

std::vector<std::int64_t> clip_frames(const io::SceneConfig& scene,
                                      const physics::FlightModel& flight,
                                      const std::optional<std::string>& frames) {
  return frames_in_count(frames, clip_frame_count(scene, flight));
}

FrameRange clip_frame_range(const io::SceneConfig& scene, const physics::FlightModel& flight,
                            const std::optional<std::string>& frames) {
  return range_in_count(frames, clip_frame_count(scene, flight));
}

std::vector<std::int64_t> frames_asked(const ClipRequest& request, std::int64_t count) {
  return request.one_range ? range_in_count(request.frames, count).frames()
                           : frames_in_count(request.frames, count);
}

std::pair<std::int64_t, std::int64_t> baked_span(const ClipRequest& request,
                                                 const std::vector<std::int64_t>& frames,
                                                 std::int64_t count) {
  const std::int64_t first =
      request.previous_frame && frames.front() > 0 ? frames.front() - 1 : frames.front();
  const std::int64_t last =
      request.next_frame && frames.back() + 1 < count ? frames.back() + 1 : frames.back();
  return {first, last};
}

void finish_clip(const io::SceneConfig& scene, const ClipRequest& request, SceneSet set,
                 Clip& clip) {
  bind_own_models(scene, clip.bound, clip.cast);
  clip.settings = frame_settings(scene, clip.bound);
  // The neighbours baked for the motion passes are checked as such, and
  // frames between those of a sparse --frames list not at all.
  std::vector<int> neighbours;
  if (request.previous_frame) neighbours.push_back(-1);
  if (request.next_frame) neighbours.push_back(1);
  scene::check_camera_views(clip.settings.camera, clip.cast.camera(), clip.settings.stroke_period_s,
                            clip.frames, neighbours);
  if (request.with_set) clip.set = std::move(set);
}

anim::BakeOptions bake_options(const io::RenderConfig& rc, std::int64_t first, std::int64_t last) {
  anim::BakeOptions bake;
  bake.fps = rc.fps;
  bake.time_scale = rc.time_scale;
  bake.first_frame = first;
  bake.last_frame = last;
  bake.motion_blur_samples = rc.motion_blur_samples;
  bake.shutter_fraction = rc.shutter_fraction;
  bake.pitch_smoothing_s = rc.pitch_smoothing_s;
  return bake;
}

scene::FrameSettings frame_settings(const io::SceneConfig& sc, const BoundModel& model) {
  scene::FrameSettings frame = sc.frame;
  frame.camera.subject_span_m = scene::wingspan_m(model.model, model.binding);
  if (frame.camera.mode == scene::CameraMode::file) {
    if (sc.camera_file.empty())
      throw InputError("camera.mode = \"file\" needs camera.file, a .glb or .gltf with a camera");
    frame.camera.file_keys =
        io::read_camera_file(io::beside_scene(sc, sc.camera_file), sc.camera_node);
    // The file's times are its clip's; the poses' are the physics'.
    for (scene::CameraKey& k : frame.camera.file_keys) k.t_s /= sc.render.time_scale;
    // What export writes as the camera's one field of view.
    frame.camera.vertical_fov_deg = frame.camera.file_keys.front().vertical_fov_deg;
  }
  frame.environment.transparent = sc.render.transparent;
  frame.trail = sc.trail.value_or(frame.camera.mode == scene::CameraMode::side);
  frame.aspect_ratio = static_cast<double>(sc.render.width_px) / sc.render.height_px;
  frame.stroke_period_s = 1.0 / sc.flight.stroke.frequency_hz;
  if (!sc.instances.empty()) {
    // The cameras frame the instances' starts and their largest wingspan.
    glm::dvec3 lo(1e300), hi(-1e300);
    double largest = 1;
    const double scene_span_m = frame.camera.subject_span_m;
    for (const io::ButterflyInstance& b : sc.instances) {
      lo = glm::min(lo, b.start_m);
      hi = glm::max(hi, b.start_m);
      double size = b.wing_length_m ? *b.wing_length_m / sc.flight.butterfly.wing_length_m : 1.0;
      // Its own model is its own size.
      if (!b.model_file.empty() && scene_span_m > 0)
        if (const scene::ModelBinding* own = model.own_binding(instance_model_path(sc, b)))
          size *= scene::wingspan_m(model.model, *own) / scene_span_m;
      largest = std::max(largest, size);
    }
    const double extent_m =
        frame.camera.subject_span_m * largest + std::max(hi.x - lo.x, hi.z - lo.z);
    frame.camera.subject_span_m = extent_m;
    frame.shadow_radius_m = static_cast<float>(std::max(3.0, extent_m));
    frame.trail = false;
  } else if (sc.flock.count > 0) {
    // The cameras frame the flock's start (its scatter and its largest
    // member), the sun's map reaches over it, and no trail: whose would it be?
    const physics::FlockParams& f = sc.flock;
    const double extent_m =
        frame.camera.subject_span_m * f.size_max + 2.0 * std::max(f.scatter_x_m, f.scatter_z_m);
    frame.camera.subject_span_m = extent_m;
    frame.shadow_radius_m = static_cast<float>(std::max(3.0, extent_m));
    frame.trail = false;
  }
  return frame;
}

Clip prepare_clip(const io::SceneConfig& scene, const ClipRequest& request) {
  if (!request.cache_file.empty()) {
    const io::FlightCache cache = io::read_flight_cache(request.cache_file);
    check_cache_identity(
        cache.identity,
        cache_identity(scene, {request.source_scene_file, request.source_overrides},
                       request.controls_file, request.allow_misses),
        request.cache_file);
    return clip_from_cache(scene, request, cache);
  }
  Clip clip;
  // The model first: wing_shape = "mesh" flies its measured wings, so the
  // flight reads them from the one load.
  clip.bound = load_bound_model(scene);
  // The set once: planning, the cast's world and the contact check read this
  // load, and a render draws it.
  SceneSet set = load_scene_set(scene);
  std::optional<CastSetup> cast_setup;
  clip.flight = clip_flight(scene, request.controls_file, &clip.bound, &cast_setup, request.quiet,
                            request.allow_misses, &set);
  // A planned flight is kept clear (clip/flight.h); a replay is the model's
  // flight as it is, said once when it meets the world.
  if (cast_count(scene) == 0 && (!request.controls_file.empty() || !scene.path)) {
    const FlightContact contact = flight_contact(scene, clip.flight, &clip.bound, &set);
    warn_of_contact(contact.text);
  }
  const std::int64_t clip_count =
      anim::frame_count(clip.flight, scene.render.fps, scene.render.time_scale);
  clip.frames = request.one_range ? clip_frame_range(scene, clip.flight, request.frames).frames()
                                  : clip_frames(scene, clip.flight, request.frames);
  if (request.check) request.check({clip.flight, clip.frames, clip.bound});
  const auto [first, last] = baked_span(request, clip.frames, clip_count);
  anim::BakeOptions bake = bake_options(scene.render, first, last);
  if (!request.motion_blur) bake.motion_blur_samples = 0;
  clip.cast = bake_cast(scene, clip.flight, bake, cast_setup, request.quiet);
  finish_clip(scene, request, std::move(set), clip);
  return clip;
}

}  // namespace papilio::clip
