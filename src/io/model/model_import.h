#pragma once
// Loads a model file (glTF/glb, FBX, OBJ, ... anything assimp reads) into
// plain scene::Model data, keeping the node hierarchy so the animation can
// drive the body and wing nodes.

#include <filesystem>

#include "scene/model.h"

namespace papilio::io {

// Node transforms are kept as authored (no flattening). Mesh vertices stay in
// their node's frame. UVs use the glTF/image convention: (0,0) is the first
// (top) texel row of Image. Throws InputError naming the path when the
// file is missing or assimp cannot read it.
scene::Model load_model(const std::filesystem::path& path);

}  // namespace papilio::io
