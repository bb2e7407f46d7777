#pragma once
// Loads a model file (glTF/GLB, FBX, Collada, OBJ, PLY, STL: kModelExtensions)
// into plain scene::Model data, keeping the node hierarchy so the animation
// can drive the body and wing nodes.

#include <filesystem>
#include <string>

#include "io/model/model_file_check.h"  // check_model_file, for the other readers
#include "scene/model.h"

namespace papilio::io {

// Node transforms are kept as authored (no flattening). Mesh vertices stay in
// their node's frame. UVs use the glTF/image convention: (0,0) is the first
// (top) texel row of Image. Throws InputError naming the path when the file
// is missing, of another format, fails check_model_file, or assimp cannot
// read it; Interrupted within 50 ms of a stop request, even inside assimp
// (scene_import.h).
scene::Model load_model(const std::filesystem::path& path);

}  // namespace papilio::io
