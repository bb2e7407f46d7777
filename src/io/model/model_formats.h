#pragma once
// Which model formats each reader takes, by file extension. Only formats
// whose structure papilio checks before assimp reads them (model_structure.h)
// are on any list: assimp's other importers are unscreened.

#include <array>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace papilio::io {

// A mesh to draw: what load_model takes ([model] file).
inline constexpr std::array<std::string_view, 7> kModelExtensions = {
    ".glb", ".gltf", ".fbx", ".dae", ".obj", ".ply", ".stl"};

// What DCC tools exchange rigs and animation in: a guide node, an instance's
// model_file (the formats the README names for both).
inline constexpr std::array<std::string_view, 3> kDccExtensions = {".glb", ".gltf", ".fbx"};

// A camera to read back: glTF carries the camera's field of view.
inline constexpr std::array<std::string_view, 2> kCameraExtensions = {".glb", ".gltf"};

// InputError "<what> <path> is a '.ase' file; a <what> is .glb, .gltf or
// .fbx" unless the path's extension (any case) is one of `allowed`.
void check_model_extension(const std::filesystem::path& path, const std::string& what,
                           std::span<const std::string_view> allowed);

}  // namespace papilio::io
