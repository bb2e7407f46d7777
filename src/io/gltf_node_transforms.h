#pragma once
// Internal to io/: works around assimp 5.2's glTF exporter, which writes a
// node transform only when aiMatrix4x4::IsIdentity() is false, and that test
// uses an epsilon of 1e-2. In a model measured in metres every offset below
// 1 cm (a wing hinge 2 mm from the body axis) silently becomes identity.
// After export we rewrite each node's transform exactly, as glTF TRS
// (translation/rotation/scale, which animation channels also require).

#include <filesystem>

#include "io/gltf_writer.h"

struct aiScene;

namespace papilio::io::detail {

// `file` is the exported .glb or .gltf; its nodes are in the exporter's order,
// a pre-order walk of scene.mRootNode.
void restore_node_transforms(const std::filesystem::path& file, const aiScene& scene, GltfFormat format);

}  // namespace papilio::io::detail
