#pragma once
// The baked Track as animation data for DCC tools: what each
// exported node does at each frame, and glTF 2.0 files that carry it.
//
// Conventions (shared by the glTF, FBX and .chan exports):
// - Metres, +Y up, +Z forward, x to the butterfly's left (MODEL.md).
// - One key per exported frame (dense: assimp writes every sampler LINEAR).
// - Key time of frame k is k / fps seconds: the clip's own frame clock, the
//   one `papilio render` numbers its PNGs by. A `--frames 120-180` export
//   keys at 2.0 .. 3.0 s, so with the DCC scene at the export fps, frame k of
//   the export sits on frame k of the render. With time_scale > 1 this is
//   clip time (slow motion), not physics time.
// - The body node's keys are its transform relative to its parent's rest
//   pose, chosen so its world placement equals the renderer's
//   (scene::body_motion composed with the body's rest world transform).
//   The wings' keys are their rest local rotation followed by +θ (left) or
//   -θ (right) about their local +Z; their translation stays the rest one.
// - The render camera is a top-level node named kCameraNodeName whose world
//   transform is the inverse of the renderer's view matrix (camera looks down
//   its local -Z, +Y up: glTF's and OpenGL's convention), with a perspective
//   glTF camera of the scene's vertical field of view and the render aspect.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "anim/track.h"
#include "io/export/gltf_writer.h"
#include "scene/camera_rig.h"
#include "scene/model.h"

namespace papilio::io {

inline constexpr const char* kCameraNodeName = "render_camera";
inline constexpr const char* kAnimationName = "flight";

// One of a flock's butterflies (docs/flocks.md): its own copy of the
// model's node tree, every node named NAME_node, under a group node NAME.
struct ExportedButterfly {
  std::string name;                    // flock_0007
  const anim::Track* track = nullptr;  // the same frames as AnimationExportInput::track
  double scale = 1;                    // keyed on its body node (the wings inherit it)
  // Its own model's nodes, when the model holds several (scene/model_merge.h);
  // unset: AnimationExportInput::binding. Only its nodes are copied.
  std::optional<scene::ModelBinding> binding;
};

struct AnimationExportInput {
  const scene::Model* model = nullptr;
  scene::ModelBinding binding;
  // The one butterfly's poses, or with a flock the cameras' (the flock's
  // mean); poses[i] is frame track->first_frame + i.
  const anim::Track* track = nullptr;
  std::vector<ExportedButterfly> flock;  // empty: the one butterfly of `track`
  scene::CameraSettings camera;          // the scene's [camera], as render uses it
  double aspect_ratio = 16.0 / 9.0;      // render width / height
  double stroke_period_s = 0.1;          // 1 / stroke frequency (camera smoothing)
};

// Seconds at which frame `frame` is keyed (see the conventions above).
inline double key_time_s(std::int64_t frame, double fps) {
  return static_cast<double>(frame) / fps;
}

// World transform of the body node for a pose, exactly as the renderer places it.
glm::dmat4 body_world_transform(const scene::Model& model, const scene::ModelBinding& binding,
                                const anim::Pose& pose);
// The body node's animated local transform (relative to its parent's rest
// world transform); `scale` times the model's size about the body, as a
// flock's member is drawn.
glm::dmat4 body_local_transform(const scene::Model& model, const scene::ModelBinding& binding,
                                const anim::Pose& pose, double scale = 1.0);

// The exported name of the butterfly's body node: the model's, or the first
// flock member's copy of it.
std::string exported_body_name(const AnimationExportInput& in);
// A wing node's animated local transform (rest local, then ±θ about local +Z).
glm::dmat4 wing_local_transform(const scene::Model& model, int wing_node, double signed_theta_rad);

// The render camera's world transform (inverse view) for a pose.
glm::dmat4 camera_world_transform(const AnimationExportInput& in, const anim::Pose& pose);

// Translation, rotation (unit quaternion) and scale of an affine transform without shear.
struct Trs {
  glm::dvec3 translation{0.0};
  glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 scale{1.0};
};
Trs decompose(const glm::dmat4& m);

// Writes the model, the animation and the camera as glTF 2.0 through assimp,
// atomically (staged beside `path`, .bin before .gltf; see export_ai_scene).
// InputError when the folder is missing or not writable.
void write_animated_gltf(const AnimationExportInput& in, const std::filesystem::path& path,
                         GltfFormat format, OutputFolder output_folder = OutputFolder::shared);

}  // namespace papilio::io
