#pragma once
// Shared by the export tests: the Track and camera an export of the default
// scene must carry, computed from the library (bake + the renderer's pose and
// camera code), and a walk of a re-imported assimp scene.

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <assimp/anim.h>
#include <assimp/scene.h>
#include <glm/glm.hpp>

#include "anim/bake.h"
#include "clip/clip.h"
#include "io/model/model_binding.h"
#include "io/model/model_import.h"
#include "io/scene/scene_file.h"
#include "scene/camera_rig.h"
#include "scene/model_span.h"
#include "scene/pose_transforms.h"

namespace papilio::testing {

struct ExpectedExport {
  io::SceneConfig scene;
  scene::Model model;
  scene::ModelBinding binding;
  anim::Track track;
  double aspect = 1;

  // Renderer-side truth for frame `frame`.
  const anim::Pose& pose(std::int64_t frame) const {
    return track.poses[static_cast<std::size_t>(frame - track.first_frame)];
  }
  glm::dmat4 node_world(int node, std::int64_t frame) const {
    return glm::dmat4(
        scene::node_world_transforms(model, binding, pose(frame))[static_cast<std::size_t>(node)]);
  }
  glm::dmat4 camera_world(std::int64_t frame) const {
    const scene::CameraView v = scene::camera_view(scene.frame.camera, pose(frame),
                                                   1.0 / scene.flight.stroke.frequency_hz, aspect);
    return glm::inverse(glm::dmat4(v.view));
  }
  int node(const std::string& name) const {
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (model.nodes[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

inline ExpectedExport expected_export(const std::vector<std::string>& overrides, double fps,
                                      std::int64_t first, std::int64_t last) {
  ExpectedExport e;
  e.scene = io::load_scene(std::nullopt, overrides);
  const auto model_file = clip::model_path(e.scene);
  e.model = io::load_model(model_file);
  e.binding = io::bind_model_nodes(e.model, "body", "wing_left", "wing_right", model_file.string());
  // The cameras frame the model's wingspan, as clip::frame_settings sets it.
  e.scene.frame.camera.subject_span_m = scene::wingspan_m(e.model, e.binding);
  anim::BakeOptions bake;
  bake.fps = fps;
  bake.first_frame = first;
  bake.last_frame = last;
  e.track = anim::bake_track(physics::make_flight_model(e.scene.flight), bake);
  e.aspect = static_cast<double>(e.scene.render.width_px) / e.scene.render.height_px;
  return e;
}

inline glm::dmat4 to_glm(const aiMatrix4x4& m) {
  glm::dmat4 out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = m[static_cast<unsigned>(r)][static_cast<unsigned>(c)];
  return out;
}

inline const aiNodeAnim* channel_for(const aiAnimation& a, const std::string& node) {
  for (unsigned i = 0; i < a.mNumChannels; ++i)
    if (node == a.mChannels[i]->mNodeName.C_Str()) return a.mChannels[i];
  return nullptr;
}

// The node's world transform at key `k` of `anim`: keyed channels replace the
// node's own translation / rotation (as glTF says), ancestors likewise.
inline glm::dmat4 animated_world(const aiScene& s, const aiAnimation& anim, const aiNode* node,
                                 unsigned k) {
  glm::dmat4 world(1.0);
  for (const aiNode* n = node; n != nullptr; n = n->mParent) {
    aiVector3D scale, pos;
    aiQuaternion rot;
    n->mTransformation.Decompose(scale, rot, pos);
    if (const aiNodeAnim* ch = channel_for(anim, n->mName.C_Str())) {
      if (ch->mNumPositionKeys > k) pos = ch->mPositionKeys[k].mValue;
      if (ch->mNumRotationKeys > k) rot = ch->mRotationKeys[k].mValue;
      if (ch->mNumScalingKeys > k) scale = ch->mScalingKeys[k].mValue;
    }
    const aiMatrix4x4 local(scale, rot, pos);
    world = to_glm(local) * world;
  }
  (void)s;
  return world;
}

inline double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
  double d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

}  // namespace papilio::testing
