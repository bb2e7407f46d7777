#pragma once
// Internal to io/export: the two halves of write_gltf, exposed so an exporter
// that adds more to the scene (animation channels for the body/wing nodes, a
// camera node) can reuse them: build, add aiAnimation/aiCamera, export.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/export/gltf_writer.h"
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
//
// `copies` given (a flock): the root "flock" holds one group node per copy,
// each a copy of the model's roots within the copy's node range, with every
// node renamed NAME_node (the meshes, materials and textures are shared). A
// model holding several butterflies' models gives each copy its own range.
struct NodeCopy {
  std::string name;
  int first_node = 0, node_end = 0;
};
AiScenePtr build_ai_scene(const scene::Model& model, const std::vector<NodeCopy>& copies = {});

// Exports through Assimp::Exporter ("glb2" / "gltf2") into one staging folder
// beside `path` (or, for OutputFolder::private_staging, straight into path's
// folder), restores the node transforms assimp rounds away, lets `edit`
// change the JSON (may be empty), and writes the file once: side files
// (.bin, named after `path`) move into place first, then the main file is
// written atomically, so a reader never sees a .gltf whose buffer is
// missing. Nothing is left behind on failure.
void export_ai_scene(const aiScene& scene, const std::filesystem::path& path, GltfFormat format,
                     const std::function<void(nlohmann::ordered_json&)>& edit = {},
                     OutputFolder output_folder = OutputFolder::shared);

}  // namespace papilio::io::detail
