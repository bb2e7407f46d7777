#pragma once
// Writes a scene::Model as glTF 2.0 (binary .glb, or .gltf + .bin) through
// assimp's exporter. The file appears atomically: it is written into a
// staging folder beside the target and renamed into place.

#include <filesystem>

#include "scene/model.h"

namespace papilio::io {

// Where an export's folder stands: shared with readers (stage beside the
// target, rename into place), or already private (a staging folder of the
// caller's: write straight into it, no second staging folder inside).
enum class OutputFolder { shared, private_staging };

enum class GltfFormat {
  glb,   // one binary file, textures embedded
  gltf,  // JSON + a .bin buffer beside it (named after the .gltf); textures embedded in the buffer
};

// .glb -> glb, .gltf -> gltf (case-insensitive); anything else is an InputError.
GltfFormat gltf_format_for_path(const std::filesystem::path& path);

// Textures are embedded as PNG. Materials keep base colour, double-sided and
// alpha_cutoff (> 0 exports alphaMode MASK with that cutoff). UVs follow the
// convention of load_model, so write_gltf then load_model round-trips.
// InputError when the output folder does not exist; std::runtime_error when
// assimp fails (no partial file is left behind).
void write_gltf(const scene::Model& model, const std::filesystem::path& path, GltfFormat format);

}  // namespace papilio::io
