#include "clip/bound_model.h"

#include <string>

#include "base/input_error.h"
#include "io/model/model_binding.h"
#include "io/model/model_formats.h"
#include "io/model/model_import.h"
#include "scene/model_merge.h"

namespace papilio::clip {
namespace {
// Each is loaded, uploaded and given its stand-ins once; 64 distinct files
// (each at most 1 GiB, io/model/model_import.h) bound the merged model.
constexpr std::size_t kMaxInstanceModelFiles = 64;
}  // namespace

std::filesystem::path model_path(const io::SceneConfig& scene) {
  if (scene.model.file.empty()) return PAPILIO_DEFAULT_MODEL;
  return io::beside_scene(scene, scene.model.file);
}

std::filesystem::path instance_model_path(const io::SceneConfig& scene,
                                          const io::ButterflyInstance& instance) {
  std::filesystem::path p = io::beside_scene(scene, instance.model_file);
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
    io::check_model_extension(file, "butterfly_instance '" + instance.name + "' model_file",
                              io::kDccExtensions);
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
      parts.meshes +=
          times * static_cast<double>(bound.model.nodes[static_cast<std::size_t>(n)].meshes.size());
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

}  // namespace papilio::clip
