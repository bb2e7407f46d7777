#pragma once
// Loads a model file (glTF/glb, FBX, OBJ, ... anything assimp reads) into
// plain scene::Model data, keeping the node hierarchy so the animation can
// drive the body and wing nodes.

#include <filesystem>
#include <string>

#include "scene/model.h"

namespace papilio::io {

// Node transforms are kept as authored (no flattening). Mesh vertices stay in
// their node's frame. UVs use the glTF/image convention: (0,0) is the first
// (top) texel row of Image. Throws InputError naming the path when the
// file is missing or assimp cannot read it.
scene::Model load_model(const std::filesystem::path& path);

// What load_model checks before assimp sees the file (it exists, is at most
// 1 GiB, and a .glb/.gltf is what its extension says, with a GLB's header
// lengths within the file): InputError "<what> <path> ..." otherwise. For any
// other file handed to assimp (a guide).
void check_model_file(const std::filesystem::path& path, const std::string& what);

}  // namespace papilio::io
