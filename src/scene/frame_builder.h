#pragma once
// Poses + camera + lights -> the plain draw list of one frame (DESIGN.md).

#include <cstddef>
#include <vector>

#include "anim/track.h"
#include "scene/camera_rig.h"
#include "scene/draw_list.h"
#include "scene/model.h"

namespace papilio::scene {

struct FrameSettings {
  CameraSettings camera;
  Environment environment;
  SunLight sun;
  bool trail = false;           // draw the flight path (default on for the side camera)
  double trail_length_s = 4.0;  // how much of the past path to draw
  double aspect_ratio = 16.0 / 9.0;
  double stroke_period_s = 0.1;  // 1 / stroke frequency
  // The ground shadow map's reach about its focus (a flock's is wider).
  float shadow_radius_m = 3.0f;
  // Drawn in every frame after the cast: the set's meshes, placed
  // (clip/scene_set.h); their mesh indices are the renderer's model's.
  std::vector<DrawItem> set_items;
};

// Every node's world transform for a butterfly at `pose`, `scale` times the
// model's size about its body (pose_transforms.h's, resized).
std::vector<glm::mat4> butterfly_node_transforms(const Model& model, const ModelBinding& binding,
                                                 const anim::Pose& pose, double scale);

// One butterfly's meshes at `pose`, `scale` times the model's size about its
// body, its colour multiplied by `tint`; `butterfly` is its index in the cast.
void append_butterfly(FrameDrawList& frame, const Model& model, const ModelBinding& binding,
                      const anim::Pose& pose, double scale, const glm::vec3& tint, int butterfly);

// Draw list for one pose; the camera follows `camera_pose` (a frame's own pose,
// also for its motion-blur sub-samples, so the blur is the butterfly's).
FrameDrawList build_frame(const Model& model, const ModelBinding& binding, const anim::Track& track,
                          const anim::Pose& pose, const anim::Pose& camera_pose,
                          const FrameSettings& settings);

}  // namespace papilio::scene
