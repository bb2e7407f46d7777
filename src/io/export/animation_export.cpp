#include "io/export/animation_export.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include <assimp/anim.h>
#include <assimp/camera.h>
#include <assimp/scene.h>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "io/export/gltf_scene_builder.h"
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
  std::vector<glm::dvec3> scales;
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
      out->mPositionKeys[i] =
          aiVectorKey(static_cast<double>(frames[i]),
                      aiVector3D(static_cast<ai_real>(t.x), static_cast<ai_real>(t.y),
                                 static_cast<ai_real>(t.z)));
    }
  }
  if (!keys.rotations.empty()) {
    out->mNumRotationKeys = static_cast<unsigned>(frames.size());
    out->mRotationKeys = new aiQuatKey[frames.size()];
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const glm::dquat& q = keys.rotations[i];
      out->mRotationKeys[i] =
          aiQuatKey(static_cast<double>(frames[i]),
                    aiQuaternion(static_cast<ai_real>(q.w), static_cast<ai_real>(q.x),
                                 static_cast<ai_real>(q.y), static_cast<ai_real>(q.z)));
    }
  }
  if (!keys.scales.empty()) {
    out->mNumScalingKeys = static_cast<unsigned>(frames.size());
    out->mScalingKeys = new aiVectorKey[frames.size()];
    for (std::size_t i = 0; i < frames.size(); ++i) {
      const glm::dvec3& v = keys.scales[i];
      out->mScalingKeys[i] =
          aiVectorKey(static_cast<double>(frames[i]),
                      aiVector3D(static_cast<ai_real>(v.x), static_cast<ai_real>(v.y),
                                 static_cast<ai_real>(v.z)));
    }
  }
  return out;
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
  if (camera_node < 0)
    throw std::runtime_error(std::string("exported glTF lost the camera node ") + kCameraNodeName);
  for (Json& node : nodes) {
    if (!node.contains("children")) continue;
    Json kept = Json::array();
    for (const Json& child : node["children"])
      if (child.get<int>() != camera_node) kept.push_back(child);
    if (kept.empty())
      node.erase("children");
    else
      node["children"] = kept;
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

}  // namespace

glm::dmat4 body_world_transform(const scene::Model& model, const scene::ModelBinding& binding,
                                const anim::Pose& pose) {
  return scene::body_motion(model, binding, pose) *
         scene::rest_world_transform(model, binding.body);
}

glm::dmat4 body_local_transform(const scene::Model& model, const scene::ModelBinding& binding,
                                const anim::Pose& pose, double scale) {
  const int parent =
      binding.body >= 0 ? model.nodes[static_cast<std::size_t>(binding.body)].parent : -1;
  glm::dmat4 world = body_world_transform(model, binding, pose);
  if (scale != 1.0)  // about the body's place, as scene::butterfly_node_transforms
    world = glm::translate(glm::dmat4(1.0), pose.body_position_m) *
            glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) *
            glm::translate(glm::dmat4(1.0), -pose.body_position_m) * world;
  return glm::inverse(scene::rest_world_transform(model, parent)) * world;
}

std::string exported_body_name(const AnimationExportInput& in) {
  if (in.flock.empty()) return in.model->nodes[static_cast<std::size_t>(in.binding.body)].name;
  const ExportedButterfly& first = in.flock.front();
  const int body = (first.binding ? *first.binding : in.binding).body;
  return first.name + "_" + in.model->nodes[static_cast<std::size_t>(body)].name;
}

glm::dmat4 wing_local_transform(const scene::Model& model, int wing_node, double signed_theta_rad) {
  return node_local(model, wing_node) *
         glm::rotate(glm::dmat4(1.0), signed_theta_rad, glm::dvec3(0, 0, 1));
}

glm::dmat4 camera_world_transform(const AnimationExportInput& in, const anim::Pose& pose) {
  const scene::CameraView view =
      scene::camera_view(in.camera, pose, in.stroke_period_s, in.aspect_ratio);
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

namespace {

// Stage 1: one key per frame for the body and each wing of every butterfly
// (the one, or each flock member's copy, prefixed), and the camera.
void collect_butterfly_keys(const AnimationExportInput& in, const scene::ModelBinding& binding,
                            const anim::Track& track, const std::string& prefix, double scale,
                            std::vector<NodeKeys>& channels) {
  const scene::Model& model = *in.model;
  auto name_of = [&](int node) {
    return node >= 0 ? prefix + model.nodes[static_cast<std::size_t>(node)].name : std::string();
  };
  NodeKeys body{name_of(binding.body), {}, {}, {}};
  NodeKeys left{name_of(binding.left_wing), {}, {}, {}};
  NodeKeys right{name_of(binding.right_wing), {}, {}, {}};
  for (std::size_t n = 0; const anim::Pose& pose : track.poses) {
    if ((n++ & 0xFFF) == 0) throw_if_stop_requested();
    const Trs b = decompose(body_local_transform(model, binding, pose, scale));
    body.translations.push_back(b.translation);
    body.rotations.push_back(b.rotation);
    if (scale != 1.0) body.scales.push_back(b.scale);
    if (binding.left_wing >= 0)
      left.rotations.push_back(
          decompose(wing_local_transform(model, binding.left_wing, pose.wing_theta_rad)).rotation);
    if (binding.right_wing >= 0)
      right.rotations.push_back(
          decompose(wing_local_transform(model, binding.right_wing, -pose.wing_theta_rad))
              .rotation);
  }
  for (NodeKeys* k : {&body, &left, &right}) {
    if (k->node.empty()) continue;
    make_continuous(k->rotations);
    channels.push_back(std::move(*k));
  }
}

std::vector<NodeKeys> collect_keys(const AnimationExportInput& in) {
  std::vector<NodeKeys> channels;
  if (in.flock.empty()) {
    collect_butterfly_keys(in, in.binding, *in.track, "", 1.0, channels);
  } else {
    for (const ExportedButterfly& b : in.flock) {
      if (b.track == nullptr || b.track->poses.size() != in.track->poses.size() ||
          b.track->first_frame != in.track->first_frame)
        throw std::invalid_argument("write_animated_gltf: flock member " + b.name +
                                    "'s track covers other frames than the camera's");
      collect_butterfly_keys(in, b.binding ? *b.binding : in.binding, *b.track, b.name + "_",
                             b.scale, channels);
    }
  }
  NodeKeys camera{kCameraNodeName, {}, {}, {}};
  for (std::size_t n = 0; const anim::Pose& pose : in.track->poses) {
    if ((n++ & 0xFFF) == 0) throw_if_stop_requested();
    const Trs c = decompose(camera_world_transform(in, pose));
    camera.translations.push_back(c.translation);
    camera.rotations.push_back(c.rotation);
  }
  make_continuous(camera.rotations);
  channels.push_back(std::move(camera));
  return channels;
}

// Stage 2a: the camera node (a child of the root for assimp; add_camera moves
// it to the top level) and its perspective camera.
void add_camera_to_scene(aiScene& scene, const AnimationExportInput& in) {
  auto* camera_node = new aiNode(kCameraNodeName);
  // Its rest transform (what a reader shows with the animation off) is the first frame's.
  const Trs first_camera = decompose(camera_world_transform(in, in.track->poses.front()));
  camera_node->mTransformation =
      to_assimp(glm::translate(glm::dmat4(1.0), first_camera.translation) *
                glm::mat4_cast(first_camera.rotation));  // no float-noise scale
  scene.mRootNode->addChildren(1, &camera_node);

  auto* cam = new aiCamera();
  cam->mName = aiString(kCameraNodeName);
  cam->mLookAt = aiVector3D(0, 0, -1);
  cam->mUp = aiVector3D(0, 1, 0);
  cam->mAspect = static_cast<float>(in.aspect_ratio);
  cam->mHorizontalFOV = static_cast<float>(std::atan(
      std::tan(glm::radians(in.camera.vertical_fov_deg) / 2) * in.aspect_ratio));  // half angle
  cam->mClipPlaneNear = static_cast<float>(in.camera.near_m);
  cam->mClipPlaneFar = static_cast<float>(in.camera.far_m);
  scene.mNumCameras = 1;
  scene.mCameras = new aiCamera* [1] { cam };
}

// Stage 2b: the "flight" animation, keyed at the frames' own numbers.
void add_animation_to_scene(aiScene& scene, const AnimationExportInput& in,
                            const std::vector<NodeKeys>& channels) {
  const anim::Track& track = *in.track;
  std::vector<std::int64_t> frames;
  for (std::size_t i = 0; i < track.poses.size(); ++i)
    frames.push_back(track.first_frame + static_cast<std::int64_t>(i));
  auto* animation = new aiAnimation();
  // assimp throws on an id used twice: keep clear of the model's own names.
  std::string animation_name = kAnimationName;
  for (const scene::ModelNode& node : in.model->nodes)
    if (node.name == animation_name) animation_name = std::string("papilio_") + kAnimationName;
  animation->mName = aiString(animation_name);
  animation->mTicksPerSecond = track.fps;  // never 0: assimp would write NaN times
  animation->mDuration = static_cast<double>(frames.back() - frames.front());
  animation->mNumChannels = static_cast<unsigned>(channels.size());
  animation->mChannels = new aiNodeAnim*[channels.size()];
  for (std::size_t i = 0; i < channels.size(); ++i)
    animation->mChannels[i] = to_node_anim(channels[i], frames);
  scene.mNumAnimations = 1;
  scene.mAnimations = new aiAnimation* [1] { animation };
}

// assimp finds nodes by name: a flock's copies (group NAME, nodes NAME_node)
// must not meet each other, the camera, the root or the animation.
void check_exported_names(const AnimationExportInput& in) {
  if (in.flock.empty()) return;
  std::set<std::string> names{kCameraNodeName, "flock", kAnimationName,
                              std::string("papilio_") + kAnimationName};
  for (const ExportedButterfly& b : in.flock) {
    auto add = [&](const std::string& name) {
      if (!names.insert(name).second)
        throw InputError("butterfly '" + b.name + "': its exported node '" + name +
                         "' has the name of another node, the camera or the animation; rename "
                         "the butterfly (its nodes are named " +
                         b.name + "_<model node>)");
    };
    add(b.name);
    const scene::ModelBinding& own = b.binding ? *b.binding : in.binding;
    for (int n = own.first_node; n < scene::node_end_of(*in.model, own); ++n)
      add(b.name + "_" + in.model->nodes[static_cast<std::size_t>(n)].name);
  }
}

}  // namespace

void write_animated_gltf(const AnimationExportInput& in, const std::filesystem::path& path,
                         GltfFormat format, OutputFolder output_folder) {
  if (in.model == nullptr || in.track == nullptr || in.track->poses.empty())
    throw std::invalid_argument("write_animated_gltf: a model and a non-empty track are required");
  const std::vector<NodeKeys> channels = collect_keys(in);
  std::vector<detail::NodeCopy> copies;
  for (const ExportedButterfly& b : in.flock) {
    const scene::ModelBinding& own = b.binding ? *b.binding : in.binding;
    copies.push_back({b.name, own.first_node, scene::node_end_of(*in.model, own)});
  }
  check_exported_names(in);
  detail::AiScenePtr scene = detail::build_ai_scene(*in.model, copies);
  add_camera_to_scene(*scene, in);
  add_animation_to_scene(*scene, in, channels);
  throw_if_stop_requested();
  // Stage 3: export, with the camera moved to the scene's top level in the same pass.
  detail::export_ai_scene(
      *scene, path, format, [&in](Json& doc) { add_camera(doc, in); }, output_folder);
}

}  // namespace papilio::io
