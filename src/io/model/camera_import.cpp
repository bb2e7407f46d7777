#include "io/model/camera_import.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/file/file_names.h"
#include "io/model/abandonable_call.h"
#include "io/model/gltf_json.h"
#include "io/model/mapped_file.h"
#include "io/model/model_file_check.h"
#include "io/model/model_formats.h"
#include "io/model/node_animation.h"
#include "io/model/scene_import.h"

namespace papilio::io {
namespace {

constexpr std::size_t kMaxCameraKeys = 1'000'000;
constexpr double kMaxCoordinateM = 1e5;  // as camera.fixed_position_m

// The glTF camera's vertical field of view on the node named `node`.
double gltf_yfov_deg(const std::filesystem::path& file, const std::string& node,
                     const std::string& where) {
  const detail::MappedFile bytes(file, "camera file");
  const std::string source = "camera file " + file.string();
  const nlohmann::json json = nlohmann::json::parse(
      detail::gltf_json_of(bytes.bytes(), lowercase_extension(file) == ".glb", source), nullptr,
      false);
  if (json.is_discarded()) throw InputError(source + " is not a glTF: its JSON does not parse");
  if (json.contains("nodes") && json["nodes"].is_array())
    for (const auto& n : json["nodes"]) {
      if (!n.is_object() || n.value("name", std::string()) != node || !n.contains("camera"))
        continue;
      const auto& index = n["camera"];
      if (!index.is_number_unsigned() || !json.contains("cameras") || !json["cameras"].is_array() ||
          index.get<std::size_t>() >= json["cameras"].size())
        throw InputError(where + ": its camera index is not a camera of the file");
      const auto& camera = json["cameras"][index.get<std::size_t>()];
      if (!camera.is_object() || camera.value("type", std::string()) != "perspective" ||
          !camera.contains("perspective") || !camera["perspective"].is_object() ||
          !camera["perspective"].contains("yfov") || !camera["perspective"]["yfov"].is_number())
        throw InputError(where + ": its camera is not a perspective camera with a yfov");
      const double yfov = camera["perspective"]["yfov"].get<double>();
      if (!(yfov > 0 && yfov < 3.1241))  // (0°, 179°)
        throw InputError(where + ": its camera's yfov " + std::to_string(yfov) +
                         " rad is not in (0°, 179°)");
      return yfov * 180 / 3.141592653589793;
    }
  throw InputError(where + ": the node carries no camera (a camera node, as Blender exports one)");
}

}  // namespace

std::vector<scene::CameraKey> read_camera_file(const std::filesystem::path& file,
                                               const std::string& node_name) {
  const std::string extension = lowercase_extension(file);
  if (std::find(kCameraExtensions.begin(), kCameraExtensions.end(), extension) ==
      kCameraExtensions.end())
    throw InputError("camera file " + file.string() +
                     ": a camera is read from glTF (.glb or .gltf), as Blender exports one");
  check_model_file(file, "camera file");
  const ImportedScene scene = import_scene(file, aiProcess_ValidateDataStructure, "camera file");
  const std::string where = file.string() + " node '" + node_name + "'";
  const aiNode* node = scene->mRootNode->FindNode(node_name.c_str());
  if (node == nullptr) {
    std::string cameras;
    for (unsigned c = 0; c < scene->mNumCameras && cameras.size() < 400; ++c) {
      cameras += cameras.empty() ? "'" : ", '";
      cameras += scene->mCameras[c]->mName.C_Str();
      cameras += '\'';
    }
    throw InputError(where + ": no node of that name (cameras in the file: " +
                     (cameras.empty() ? std::string("none") : cameras) + ")");
  }
  // The JSON of a large .gltf takes a while to parse: abandonable, as the import is.
  auto fov_deg_read = std::make_shared<double>(0.0);
  detail::run_abandonable([fov_deg_read, file, node_name, where] {
    *fov_deg_read = gltf_yfov_deg(file, node_name, where);
  });
  const double fov_deg = *fov_deg_read;
  // The keys: the node's own channel, in the first animation that moves it.
  const aiAnimation* animation = nullptr;
  const aiNodeAnim* channel = nullptr;
  for (unsigned a = 0; a < scene->mNumAnimations && channel == nullptr; ++a)
    if ((channel = detail::channel_of(*scene->mAnimations[a], *node)))
      animation = scene->mAnimations[a];
  std::vector<double> ticks;
  if (channel != nullptr) {
    if (!(animation->mTicksPerSecond > 0) || !std::isfinite(animation->mTicksPerSecond))
      throw InputError(where + ": its animation has no time base (ticks per second)");
    // Before any sampling: a NaN time or a zero rotation would pass as a wrong camera.
    detail::check_node_keys(*animation, *node, file.string());
    const bool moves = channel->mNumPositionKeys >= channel->mNumRotationKeys;
    const unsigned count = moves ? channel->mNumPositionKeys : channel->mNumRotationKeys;
    if (count > kMaxCameraKeys)
      throw InputError(where + ": " + std::to_string(count) + " keys; at most " +
                       std::to_string(kMaxCameraKeys));
    for (unsigned i = 0; i < count; ++i)
      ticks.push_back(moves ? channel->mPositionKeys[i].mTime : channel->mRotationKeys[i].mTime);
  }
  if (ticks.empty()) ticks.push_back(0.0);  // a camera that does not move
  std::vector<scene::CameraKey> keys;
  keys.reserve(ticks.size());
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    if ((i & 0xFFFF) == 0) throw_if_stop_requested();
    scene::CameraKey k;
    k.t_s = animation ? ticks[i] / animation->mTicksPerSecond : 0.0;
    k.camera_to_world = detail::node_world_at(*node, animation, ticks[i]);
    k.vertical_fov_deg = fov_deg;
    const glm::dvec3 p(k.camera_to_world[3]);
    const bool finite_time = std::isfinite(k.t_s) && k.t_s >= 0 && k.t_s <= 1e6;
    if (!finite_time || !(std::abs(p.x) <= kMaxCoordinateM && std::abs(p.y) <= kMaxCoordinateM &&
                          std::abs(p.z) <= kMaxCoordinateM))
      throw InputError(where + " key " + std::to_string(i + 1) +
                       ": its time must be in [0, 1e6] s and its position within ±1e5 m");
    if (!keys.empty() && !(k.t_s > keys.back().t_s))
      throw InputError(where + " key " + std::to_string(i + 1) + ": key times must increase");
    // A rigid camera: unit axes (scale taken out), so the view is its inverse.
    for (int c = 0; c < 3; ++c) {
      const double length = glm::length(glm::dvec3(k.camera_to_world[c]));
      if (!(length > 1e-9 && std::isfinite(length)))
        throw InputError(where + " key " + std::to_string(i + 1) + ": its transform is degenerate");
      k.camera_to_world[c] /= length;
    }
    keys.push_back(k);
  }
  return keys;
}

}  // namespace papilio::io
