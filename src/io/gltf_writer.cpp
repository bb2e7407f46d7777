#include "io/gltf_writer.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include "io/gltf_node_transforms.h"
#include "io/gltf_scene_builder.h"
#include "physics/input_error.h"

namespace papilio::io {
namespace {

// Resolves relative names against a folder. Lets the exporter see a bare file
// name, so the .gltf's buffer URI is "name.bin" (not a path into the staging folder).
class FolderIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit FolderIOSystem(std::filesystem::path folder) : folder_(std::move(folder)) {}
  bool Exists(const char* file) const override { return DefaultIOSystem::Exists(resolve(file).c_str()); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    return DefaultIOSystem::Open(resolve(file).c_str(), mode);
  }

 private:
  std::string resolve(const char* file) const {
    const std::filesystem::path p(file);
    return (p.is_absolute() ? p : folder_ / p).string();
  }
  std::filesystem::path folder_;
};

std::filesystem::path make_staging_folder(const std::filesystem::path& folder, const std::string& file_name) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path staging =
        folder / ("." + file_name + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::error_code error;
    if (std::filesystem::create_directory(staging, error)) return staging;
    if (error) {
      throw InputError("cannot create a temporary folder in " + folder.string() + " (" + error.message() +
                       "); the output folder must be writable");
    }
  }
  throw std::runtime_error("cannot find a free temporary folder name in " + folder.string());
}

}  // namespace

GltfFormat gltf_format_for_path(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".glb") return GltfFormat::glb;
  if (ext == ".gltf") return GltfFormat::gltf;
  throw InputError("output file " + path.string() + " has extension '" + path.extension().string() +
                   "'; glTF output must end in .glb or .gltf");
}

void write_gltf(const scene::Model& model, const std::filesystem::path& path, GltfFormat format) {
  const detail::AiScenePtr scene = detail::build_ai_scene(model);
  detail::export_ai_scene(*scene, path, format);
}

namespace detail {

void export_ai_scene(const aiScene& scene, const std::filesystem::path& path, GltfFormat format) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    throw InputError("output folder " + folder.string() + " (for " + path.string() + ") does not exist");
  }
  const std::string file_name = path.filename().string();
  const std::filesystem::path staging = make_staging_folder(folder, file_name);
  try {
    Assimp::Exporter exporter;
    exporter.SetIOHandler(new FolderIOSystem(staging));  // the exporter owns it
    const char* format_id = format == GltfFormat::glb ? "glb2" : "gltf2";
    if (exporter.Export(&scene, format_id, file_name.c_str()) != AI_SUCCESS) {
      throw std::runtime_error("assimp could not export " + path.string() + ": " + exporter.GetErrorString());
    }
    restore_node_transforms(staging / file_name, scene, format);
    // Move side files (.bin) first, the main file last: a reader never sees
    // a .gltf whose buffer is missing.
    std::vector<std::filesystem::path> side_files;
    for (const auto& entry : std::filesystem::directory_iterator(staging)) {
      if (entry.path().filename() != file_name) side_files.push_back(entry.path());
    }
    std::sort(side_files.begin(), side_files.end());
    for (const auto& side : side_files) std::filesystem::rename(side, folder / side.filename());
    std::filesystem::rename(staging / file_name, path);
    std::filesystem::remove(staging);
  } catch (...) {
    std::filesystem::remove_all(staging, error);
    throw;
  }
}

}  // namespace detail
}  // namespace papilio::io
