#include "cli/clip_setup.h"

#include <algorithm>
#include <sstream>

#include "base/input_error.h"
#include "io/export/camera_file.h"
#include "io/model/model_binding.h"
#include "io/model/model_import.h"
#include "io/scene/scene_file.h"
#include "scene/model_merge.h"
#include "scene/model_span.h"

namespace papilio::cli {
namespace {
// Each is loaded, uploaded and given its stand-ins once; 64 distinct files
// (each at most 1 GiB, io/model/model_import.h) bound the merged model.
constexpr std::size_t kMaxInstanceModelFiles = 64;
}  // namespace

std::filesystem::path model_path(const io::SceneConfig& scene) {
  if (scene.model.file.empty()) return PAPILIO_DEFAULT_MODEL;
  std::filesystem::path p = scene.model.file;
  if (p.is_relative() && !scene.source_dir.empty()) p = std::filesystem::path(scene.source_dir) / p;
  return p;
}

std::filesystem::path instance_model_path(const io::SceneConfig& scene,
                                          const io::ButterflyInstance& instance) {
  std::filesystem::path p = instance.model_file;
  if (p.is_relative() && !scene.source_dir.empty()) p = std::filesystem::path(scene.source_dir) / p;
  // One spelling per file: ./a.glb, a.glb and an absolute path are one model.
  std::error_code ignored;
  const std::filesystem::path canonical = std::filesystem::weakly_canonical(p, ignored);
  return canonical.empty() ? p : canonical;
}

BoundModel load_model_file(const io::SceneConfig& scene, const std::filesystem::path& file) {
  BoundModel b;
  b.file = file;
  b.model = io::load_model(b.file);
  b.binding = io::bind_model_nodes(b.model, scene.model.body_node, scene.model.left_wing_node,
                                   scene.model.right_wing_node, b.file.string());
  return b;
}

BoundModel load_bound_model(const io::SceneConfig& scene) {
  BoundModel b = load_model_file(scene, model_path(scene));
  // Each instance's own model file, once, its nodes after the scene's: the
  // scene's butterflies draw only the scene model's.
  b.binding.node_end = static_cast<int>(b.model.nodes.size());
  std::error_code ignored;
  const std::filesystem::path scene_file = std::filesystem::weakly_canonical(b.file, ignored);
  for (const io::ButterflyInstance& instance : scene.instances) {
    if (instance.model_file.empty()) continue;
    const std::filesystem::path file = instance_model_path(scene, instance);
    if (b.own_binding(file)) continue;
    if (file == scene_file) {  // the scene's own model, named again
      b.own_models.push_back({file, b.binding});
      continue;
    }
    if (b.own_models.size() >= kMaxInstanceModelFiles)
      throw InputError("butterfly_instance '" + instance.name + "': model_file '" +
                       instance.model_file + "' would be model file " +
                       std::to_string(kMaxInstanceModelFiles + 1) + "; a scene's instances bring " +
                       "at most " + std::to_string(kMaxInstanceModelFiles) + " model files");
    const BoundModel own = load_model_file(scene, file);
    b.own_models.push_back({file, scene::append_model(b.model, own.model, own.binding)});
  }
  return b;
}

const scene::ModelBinding* BoundModel::own_binding(const std::filesystem::path& other) const {
  for (const auto& [file, binding] : own_models)
    if (file == other) return &binding;
  return nullptr;
}

CastParts cast_parts(const io::SceneConfig& scene, const BoundModel& bound, int count) {
  auto add = [&](const scene::ModelBinding& b, double times, CastParts& parts) {
    for (int n = b.first_node; n < scene::node_end_of(bound.model, b); ++n) {
      parts.nodes += times;
      parts.meshes += times * static_cast<double>(
                                  bound.model.nodes[static_cast<std::size_t>(n)].meshes.size());
    }
  };
  CastParts parts;
  if (scene.instances.empty()) {
    add(bound.binding, count, parts);
    return parts;
  }
  for (const io::ButterflyInstance& b : scene.instances) {
    const scene::ModelBinding* own =
        b.model_file.empty() ? nullptr : bound.own_binding(instance_model_path(scene, b));
    add(own ? *own : bound.binding, 1.0, parts);
  }
  return parts;
}

void bind_own_models(const io::SceneConfig& scene, const BoundModel& bound, scene::Cast& cast) {
  for (std::size_t k = 0; k < scene.instances.size() && k < cast.members.size(); ++k)
    if (!scene.instances[k].model_file.empty())
      cast.members[k].binding = *bound.own_binding(instance_model_path(scene, scene.instances[k]));
}

namespace {

// The clip's frame count, bounded in double before it becomes an integer.
std::int64_t clip_frame_count(const io::SceneConfig& scene, const physics::FlightModel& flight) {
  // The flight's own duration: a planned flight or group lasts as its path does.
  const double frames =
      flight.params.simulation.duration_s * scene.render.fps * scene.render.time_scale;
  if (!(frames <= io::kMaxClipFrames)) {
    std::ostringstream m;
    m << "the flight's duration (" << flight.params.simulation.duration_s
      << " s) x render.fps x render.time_scale = " << frames
      << " frames; a clip has at most " << io::kMaxClipFrames << " (lower --fps or --time-scale)";
    throw InputError(m.str());
  }
  return anim::frame_count(flight, scene.render.fps, scene.render.time_scale);
}

}  // namespace

std::vector<std::int64_t> clip_frames(const io::SceneConfig& scene,
                                      const physics::FlightModel& flight,
                                      const std::optional<std::string>& frames) {
  const std::int64_t count = clip_frame_count(scene, flight);
  if (!frames) return whole_clip(0, count).frames();
  return frames_in_clip(parse_frame_list(*frames), 0, count);
}

FrameRange clip_frame_range(const io::SceneConfig& scene, const physics::FlightModel& flight,
                            const std::optional<std::string>& frames) {
  const std::int64_t count = clip_frame_count(scene, flight);
  if (frames &&
      (frames->find(',') != std::string::npos || frames->find(':') != std::string::npos)) {
    throw InputError("--frames " + *frames +
                     ": an export keys every frame of one range; give A-B (no list, no step)");
  }
  const FrameRange range = frames ? parse_frame_range(*frames) : whole_clip(0, count);
  check_within_clip(range, 0, count);
  return range;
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
    std::filesystem::path file = sc.camera_file;
    if (file.is_relative() && !sc.source_dir.empty()) file = sc.source_dir / file;
    frame.camera.file_keys = io::read_camera_file(file, sc.camera_node);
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
    const double extent_m = frame.camera.subject_span_m * f.size_max +
                            2.0 * std::max(f.scatter_x_m, f.scatter_z_m);
    frame.camera.subject_span_m = extent_m;
    frame.shadow_radius_m = static_cast<float>(std::max(3.0, extent_m));
    frame.trail = false;
  }
  return frame;
}

}  // namespace papilio::cli
