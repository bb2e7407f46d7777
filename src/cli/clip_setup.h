#pragma once
// What `render` and `export` both derive from a scene, so the two line up by
// construction: the flight, the clip's frames, the bound model, the bake and
// the camera's frame settings.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "anim/bake.h"
#include "cli/frame_range.h"
#include "io/scene/scene_config.h"
#include "scene/frame_builder.h"
#include "scene/cast.h"
#include "scene/model.h"

namespace papilio::cli {

// The model file a scene names, resolved against the scene's folder, or the bundled asset.
std::filesystem::path model_path(const io::SceneConfig& scene);

struct BoundModel {
  std::filesystem::path file;
  scene::Model model;  // the scene's, then each instance's own model file after it
  scene::ModelBinding binding;
  // Each instance model file's nodes in `model` (scene/model_merge.h).
  std::vector<std::pair<std::filesystem::path, scene::ModelBinding>> own_models;
  const scene::ModelBinding* own_binding(const std::filesystem::path& file) const;
};

// Loads the scene's model and finds its body and wing nodes, then each
// instance's own model_file (bound by the same [model] node names), once
// each (InputError naming the file otherwise).
BoundModel load_bound_model(const io::SceneConfig& scene);

// One model file bound by the scene's [model] node names.
BoundModel load_model_file(const io::SceneConfig& scene, const std::filesystem::path& file);

// An instance's model_file, resolved against the scene's folder.
std::filesystem::path instance_model_path(const io::SceneConfig& scene,
                                          const io::ButterflyInstance& instance);

// Every butterfly's own meshes and nodes summed (each instance's model, or
// the scene's): what a frame draws and an export copies.
struct CastParts {
  double meshes = 0, nodes = 0;
};
CastParts cast_parts(const io::SceneConfig& scene, const BoundModel& bound, int count);

// Instances with their own model file draw its nodes (CastMember::binding).
void bind_own_models(const io::SceneConfig& scene, const BoundModel& bound, scene::Cast& cast);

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

}  // namespace papilio::cli
