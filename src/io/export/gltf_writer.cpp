#include "io/export/gltf_writer.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <assimp/DefaultIOSystem.h>
#include <assimp/scene.h>
#include <assimp/Exporter.hpp>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/export/gltf_document.h"
#include "io/export/gltf_scene_builder.h"
#include "io/file/atomic_file.h"
#include "io/file/file_names.h"
#include "io/file/staging.h"

namespace papilio::io {
namespace {

// Resolves relative names against a folder. Lets the exporter see a bare file
// name, so the .gltf's buffer URI is "name.bin" (not a path into the staging folder).
class FolderIOSystem : public Assimp::DefaultIOSystem {
 public:
  explicit FolderIOSystem(std::filesystem::path folder) : folder_(std::move(folder)) {}
  bool Exists(const char* file) const override {
    return DefaultIOSystem::Exists(resolve(file).c_str());
  }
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

// assimp names the glTF buffer after the file and throws ("Two objects with
// the same ID exist!") when that name equals another object's (an output
// called flight.gltf and the animation "flight"). So it writes under a fixed
// internal name; the buffer URI and the .bin are renamed afterwards.
constexpr const char* kInternalStem = "papilio_export_file";

}  // namespace

GltfFormat gltf_format_for_path(const std::filesystem::path& path) {
  const std::string ext = lowercase_extension(path);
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

void export_ai_scene(const aiScene& scene, const std::filesystem::path& path, GltfFormat format,
                     const std::function<void(nlohmann::ordered_json&)>& edit,
                     OutputFolder output_folder) {
  const std::filesystem::path folder = folder_of(path);
  const std::string internal_bin = std::string(kInternalStem) + ".bin";
  const std::string internal_name =
      std::string(kInternalStem) + (format == GltfFormat::glb ? ".glb" : ".gltf");
  const std::string bin_name = path.stem().string() + ".bin";
  std::optional<StagingFolder> staging;
  if (output_folder == OutputFolder::shared) staging.emplace(path);
  const std::filesystem::path work = staging ? staging->path() : folder;

  // Stage 1: assimp writes the file (and, for .gltf, its .bin) into the work folder.
  Assimp::Exporter exporter;
  exporter.SetIOHandler(new FolderIOSystem(work));  // the exporter owns it
  const char* format_id = format == GltfFormat::glb ? "glb2" : "gltf2";
  if (exporter.Export(&scene, format_id, internal_name.c_str()) != AI_SUCCESS) {
    throw std::runtime_error("assimp could not export " + path.string() + ": " +
                             exporter.GetErrorString());
  }

  throw_if_stop_requested();  // assimp cannot be stopped midway; its files go with the staging
                              // folder

  // Stage 2: one pass over the JSON for everything assimp gets wrong or leaves out.
  GltfDocument document = read_gltf_document(work / internal_name, format);
  std::filesystem::remove(work / internal_name);
  restore_node_transforms(document.json, scene);
  if (edit) edit(document.json);
  if (document.json.contains("buffers")) {
    for (auto& buffer : document.json["buffers"])
      if (buffer.value("uri", std::string()) == internal_bin) buffer["uri"] = bin_name;
  }

  // Stage 3: the .bin into place first, the main file last and atomically.
  // (assimp embeds textures, so the .bin is the only side file it writes.)
  if (std::filesystem::exists(work / internal_bin))
    std::filesystem::rename(work / internal_bin, folder / bin_name);
  write_file_atomically(path, gltf_document_bytes(document));
}

}  // namespace detail
}  // namespace papilio::io
