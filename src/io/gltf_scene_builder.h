#pragma once
// Internal to io/: the two halves of write_gltf, exposed so an exporter that
// adds more to the scene (animation channels for the body/wing nodes, a
// camera node) can reuse them: build, add aiAnimation/aiCamera, export.

#include <filesystem>
#include <memory>

#include "io/gltf_writer.h"
#include "scene/model.h"

struct aiScene;

namespace papilio::io::detail {

struct AiSceneDeleter {
  void operator()(aiScene* scene) const;
};
using AiScenePtr = std::unique_ptr<aiScene, AiSceneDeleter>;

// Node names and hierarchy are kept; a model with several roots gets a
// synthetic root named "root". Mesh i of the model is aiScene mesh i, node i
// is reachable by name (aiNode::FindNode).
AiScenePtr build_ai_scene(const scene::Model& model);

// Exports through Assimp::Exporter ("glb2" / "gltf2") into a staging folder
// beside `path`, then renames the result into place.
void export_ai_scene(const aiScene& scene, const std::filesystem::path& path, GltfFormat format);

}  // namespace papilio::io::detail
