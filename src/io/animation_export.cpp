#include "io/animation_export.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include <assimp/anim.h>
#include <assimp/camera.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "io/gltf_scene_builder.h"
#include "io/frame_pattern.h"
#include "physics/input_error.h"
#include "scene/pose_transforms.h"

namespace papilio::io {
namespace {

using Json = nlohmann::ordered_json;

glm::dmat4 node_local(const scene::Model& model, int node) {
  return glm::dmat4(model.nodes[static_cast<std::size_t>(node)].local_transform);
}

aiMatrix4x4 to_assimp(const glm::dmat4& m) {
  aiMatrix4x4 out;
  for (unsigned row = 0; row < 4; ++row)
    for (unsigned col = 0; col < 4; ++col)
      out[row][col] = static_cast<ai_real>(m[static_cast<int>(col)][static_cast<int>(row)]);
  return out;
}

// Keys of one node, in frame order; empty vectors mean "no such channel".
struct NodeKeys {
  std::string node;
  std::vector<glm::dvec3> translations;
  std::vector<glm::dquat> rotations;
};

// Consecutive quaternions on the same hemisphere, so LINEAR (slerp) takes the short way.
void make_continuous(std::vector<glm::dquat>& q) {
  for (std::size_t i = 1; i < q.size(); ++i)
    if (glm::dot(q[i - 1], q[i]) < 0.0) q[i] = -q[i];
}

aiNodeAnim* to_node_anim(const NodeKeys& keys, const std::vector<std::int64_t>& frames) {
  auto* out = new aiNodeAnim();
  out->mNodeName = aiString(keys.node);
  if (!keys.translations.empty()) {
    out->mNumPositionKeys = static_cast<unsigned>(frames.size());
    out->mPositionKeys = new aiVectorKey[frames.size()];
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const glm::dvec3& t = keys.translations[i];
      // Ticks per second = fps, so a key's time in ticks is its frame number.
      out->mPositionKeys[i] = aiVectorKey(static_cast<double>(frames[i]),
                                          aiVector3D(static_cast<ai_real>(t.x), static_cast<ai_real>(t.y),
                                                     static_cast<ai_real>(t.z)));
    }
  }
  if (!keys.rotations.empty()) {
    out->mNumRotationKeys = static_cast<unsigned>(frames.size());
    out->mRotationKeys = new aiQuatKey[frames.size()];
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const glm::dquat& q = keys.rotations[i];
      out->mRotationKeys[i] = aiQuatKey(static_cast<double>(frames[i]),
                                        aiQuaternion(static_cast<ai_real>(q.w), static_cast<ai_real>(q.x),
                                                     static_cast<ai_real>(q.y), static_cast<ai_real>(q.z)));
    }
  }
  return out;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot reopen exported file " + file.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& file, const std::string& head, const std::vector<std::uint8_t>& tail) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  out.write(reinterpret_cast<const char*>(tail.data()), static_cast<std::streamsize>(tail.size()));
  out.flush();
  if (!out) throw std::runtime_error("cannot rewrite exported file " + file.string());
}

std::uint32_t read_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
         std::uint32_t(b[at + 3]) << 24;
}

void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>(v >> (8 * i)));
}

// assimp 5.2.5's glTF exporter writes no cameras and puts every node under the
// one root; here the camera node leaves the butterfly's hierarchy for the
// scene's top level (node indices are unchanged, so animation targets stay
// valid) and gets its perspective camera.
void add_camera(Json& doc, const AnimationExportInput& in) {
  Json& nodes = doc["nodes"];
  int camera_node = -1;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].value("name", std::string()) == kCameraNodeName) camera_node = static_cast<int>(i);
  if (camera_node < 0) throw std::runtime_error(std::string("exported glTF lost the camera node ") + kCameraNodeName);
  for (Json& node : nodes) {
    if (!node.contains("children")) continue;
    Json kept = Json::array();
    for (const Json& child : node["children"])
      if (child.get<int>() != camera_node) kept.push_back(child);
    if (kept.empty()) node.erase("children");
    else node["children"] = kept;
  }
  const int scene_index = doc.value("scene", 0);
  Json& scene = doc["scenes"][static_cast<std::size_t>(scene_index)];
  scene["nodes"].push_back(camera_node);
  Json perspective;
  perspective["aspectRatio"] = in.aspect_ratio;
  perspective["yfov"] = glm::radians(in.camera.vertical_fov_deg);
  perspective["zfar"] = in.camera.far_m;
  perspective["znear"] = in.camera.near_m;
  Json camera;
  camera["name"] = kCameraNodeName;
  camera["type"] = "perspective";
  camera["perspective"] = perspective;
  doc["cameras"] = Json::array({camera});
  nodes[static_cast<std::size_t>(camera_node)]["camera"] = 0;
}

void patch_file(const std::filesystem::path& file, GltfFormat format, const AnimationExportInput& in,
                const std::string& internal_bin, const std::string& bin_name) {
  std::vector<std::uint8_t> bytes = read_bytes(file);
  if (format == GltfFormat::gltf) {
    Json doc = Json::parse(bytes.begin(), bytes.end());
    add_camera(doc, in);
    for (Json& buffer : doc["buffers"])
      if (buffer.value("uri", std::string()) == internal_bin) buffer["uri"] = bin_name;
    write_bytes(file, doc.dump(2), {});
    return;
  }
  if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0 || std::memcmp(&bytes[16], "JSON", 4) != 0)
    throw std::runtime_error("exported file " + file.string() + " is not a GLB with a JSON chunk");
  const std::uint32_t json_length = read_u32(bytes, 12);
  if (20 + std::size_t(json_length) > bytes.size()) throw std::runtime_error("truncated GLB " + file.string());
  Json doc = Json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  add_camera(doc, in);
  std::string json = doc.dump();
  while (json.size() % 4 != 0) json.push_back(' ');
  const std::vector<std::uint8_t> rest(bytes.begin() + 20 + json_length, bytes.end());
  std::string head = "glTF";
  put_u32(head, 2);
  put_u32(head, static_cast<std::uint32_t>(12 + 8 + json.size() + rest.size()));
  put_u32(head, static_cast<std::uint32_t>(json.size()));
  head += "JSON";
  head += json;
  write_bytes(file, head, rest);
}

std::filesystem::path make_staging_folder(const std::filesystem::path& folder, const std::string& name) {
  static std::atomic<unsigned> counter{0};
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::filesystem::path staging =
        folder / ("." + name + ".export-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::error_code error;
    if (std::filesystem::create_directory(staging, error)) return staging;
    if (error)
      throw InputError("cannot write into the output folder " + folder.string() + " (" + error.message() + ")");
  }
  throw std::runtime_error("cannot find a free temporary folder name in " + folder.string());
}

}  // namespace

glm::dmat4 rest_world_transform(const scene::Model& model, int node) {
  glm::dmat4 world(1.0);
  for (int n = node; n >= 0; n = model.nodes[static_cast<std::size_t>(n)].parent) world = node_local(model, n) * world;
  return world;
}

glm::dmat4 body_world_transform(const scene::Model& model, const scene::ModelBinding& binding,
                                const anim::Pose& pose) {
  return scene::body_motion(model, binding, pose) * rest_world_transform(model, binding.body);
}

glm::dmat4 body_local_transform(const scene::Model& model, const scene::ModelBinding& binding,
                                const anim::Pose& pose) {
  const int parent = binding.body >= 0 ? model.nodes[static_cast<std::size_t>(binding.body)].parent : -1;
  return glm::inverse(rest_world_transform(model, parent)) * body_world_transform(model, binding, pose);
}

glm::dmat4 wing_local_transform(const scene::Model& model, int wing_node, double signed_theta_rad) {
  return node_local(model, wing_node) * glm::rotate(glm::dmat4(1.0), signed_theta_rad, glm::dvec3(0, 0, 1));
}

glm::dmat4 camera_world_transform(const AnimationExportInput& in, const anim::Pose& pose) {
  const scene::CameraView view = scene::camera_view(in.camera, pose, in.stroke_period_s, in.aspect_ratio);
  // Exactly the view the renderer draws with (built in double, rounded to float), inverted.
  return glm::inverse(glm::dmat4(view.view));
}

Trs decompose(const glm::dmat4& m) {
  Trs out;
  out.translation = glm::dvec3(m[3]);
  glm::dmat3 r(m);
  for (int c = 0; c < 3; ++c) {
    out.scale[c] = glm::length(r[c]);
    if (out.scale[c] > 0) r[c] /= out.scale[c];
  }
  if (glm::determinant(r) < 0) {  // a mirror: put it in the scale
    out.scale.x = -out.scale.x;
    r[0] = -r[0];
  }
  out.rotation = glm::normalize(glm::quat_cast(r));
  return out;
}

void write_animated_gltf(const AnimationExportInput& in, const std::filesystem::path& path, GltfFormat format) {
  if (in.model == nullptr || in.track == nullptr || in.track->poses.empty())
    throw std::invalid_argument("write_animated_gltf: a model and a non-empty track are required");
  const scene::Model& model = *in.model;
  const anim::Track& track = *in.track;
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  check_output_folder(folder);

  std::vector<std::int64_t> frames;
  for (std::size_t i = 0; i < track.poses.size(); ++i)
    frames.push_back(track.first_frame + static_cast<std::int64_t>(i));

  NodeKeys body{model.nodes[static_cast<std::size_t>(in.binding.body)].name, {}, {}};
  NodeKeys left{in.binding.left_wing >= 0 ? model.nodes[static_cast<std::size_t>(in.binding.left_wing)].name : "", {}, {}};
  NodeKeys right{in.binding.right_wing >= 0 ? model.nodes[static_cast<std::size_t>(in.binding.right_wing)].name : "", {}, {}};
  NodeKeys camera{kCameraNodeName, {}, {}};
  for (const anim::Pose& pose : track.poses) {
    const Trs b = decompose(body_local_transform(model, in.binding, pose));
    body.translations.push_back(b.translation);
    body.rotations.push_back(b.rotation);
    if (in.binding.left_wing >= 0)
      left.rotations.push_back(decompose(wing_local_transform(model, in.binding.left_wing, pose.wing_theta_rad)).rotation);
    if (in.binding.right_wing >= 0)
      right.rotations.push_back(
          decompose(wing_local_transform(model, in.binding.right_wing, -pose.wing_theta_rad)).rotation);
    const Trs c = decompose(camera_world_transform(in, pose));
    camera.translations.push_back(c.translation);
    camera.rotations.push_back(c.rotation);
  }
  std::vector<NodeKeys*> channels{&body, &left, &right, &camera};
  channels.erase(std::remove_if(channels.begin(), channels.end(), [](const NodeKeys* k) { return k->node.empty(); }),
                 channels.end());
  for (NodeKeys* k : channels) make_continuous(k->rotations);

  detail::AiScenePtr scene = detail::build_ai_scene(model);
  // The camera node: a child of the root for assimp, moved to the top level afterwards.
  auto* camera_node = new aiNode(kCameraNodeName);
  // Its rest transform (what a reader shows with the animation off) is the first frame's.
  const Trs first_camera = decompose(camera_world_transform(in, track.poses.front()));
  camera_node->mTransformation = to_assimp(glm::translate(glm::dmat4(1.0), first_camera.translation) *
                                           glm::mat4_cast(first_camera.rotation));  // no float-noise scale
  scene->mRootNode->addChildren(1, &camera_node);

  auto* cam = new aiCamera();
  cam->mName = aiString(kCameraNodeName);
  cam->mLookAt = aiVector3D(0, 0, -1);
  cam->mUp = aiVector3D(0, 1, 0);
  cam->mAspect = static_cast<float>(in.aspect_ratio);
  cam->mHorizontalFOV = static_cast<float>(
      std::atan(std::tan(glm::radians(in.camera.vertical_fov_deg) / 2) * in.aspect_ratio));  // half angle
  cam->mClipPlaneNear = static_cast<float>(in.camera.near_m);
  cam->mClipPlaneFar = static_cast<float>(in.camera.far_m);
  scene->mNumCameras = 1;
  scene->mCameras = new aiCamera*[1]{cam};

  auto* animation = new aiAnimation();
  // assimp throws on an id used twice: keep clear of the model's own names.
  std::string animation_name = kAnimationName;
  for (const scene::ModelNode& node : model.nodes)
    if (node.name == animation_name) animation_name = std::string("papilio_") + kAnimationName;
  animation->mName = aiString(animation_name);
  animation->mTicksPerSecond = track.fps;  // never 0: assimp would write NaN times
  animation->mDuration = static_cast<double>(frames.back() - frames.front());
  animation->mNumChannels = static_cast<unsigned>(channels.size());
  animation->mChannels = new aiNodeAnim*[channels.size()];
  for (std::size_t i = 0; i < channels.size(); ++i) animation->mChannels[i] = to_node_anim(*channels[i], frames);
  scene->mNumAnimations = 1;
  scene->mAnimations = new aiAnimation*[1]{animation};

  // assimp names the glTF buffer after the file and throws ("Two objects with
  // the same ID exist!") when that name equals another object's (an output
  // called flight.gltf and the animation "flight"). So it writes under a fixed
  // internal name; the buffer URI and the .bin are renamed afterwards.
  const std::string name = path.filename().string();
  const std::string internal_stem = "papilio_export_file";
  const std::string internal = internal_stem + (format == GltfFormat::glb ? ".glb" : ".gltf");
  const std::string bin_name = path.stem().string() + ".bin";
  const std::filesystem::path staging = make_staging_folder(folder, name);
  try {
    detail::export_ai_scene(*scene, staging / internal, format);
    patch_file(staging / internal, format, in, internal_stem + ".bin", bin_name);
    std::vector<std::filesystem::path> side_files;
    for (const auto& entry : std::filesystem::directory_iterator(staging))
      if (entry.path().filename() != internal) side_files.push_back(entry.path());
    std::sort(side_files.begin(), side_files.end());
    for (const auto& side : side_files) {
      const std::string side_name = side.filename().string();
      std::filesystem::rename(side, folder / (side_name == internal_stem + ".bin" ? bin_name : side_name));
    }
    std::filesystem::rename(staging / internal, path);
    std::filesystem::remove(staging);
  } catch (...) {
    std::error_code ignored;  // already failing; keep the original error
    std::filesystem::remove_all(staging, ignored);
    throw;
  }
}

}  // namespace papilio::io
