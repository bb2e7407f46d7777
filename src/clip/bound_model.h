#pragma once
// The butterfly model a clip draws: the scene's [model] file bound by its
// node names, with each instance's own model file appended after it.

#include <filesystem>
#include <utility>
#include <vector>

#include "io/scene/scene_config.h"
#include "scene/cast.h"
#include "scene/model.h"

namespace papilio::clip {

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

}  // namespace papilio::clip
