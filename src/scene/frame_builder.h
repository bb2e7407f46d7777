#pragma once
// Poses + camera + lights -> the plain draw list of one frame (DESIGN.md).

#include <cstddef>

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
};

// Draw list for one pose; the camera follows `camera_pose` (a frame's own pose,
// also for its motion-blur sub-samples, so the blur is the butterfly's).
FrameDrawList build_frame(const Model& model, const ModelBinding& binding, const anim::Track& track,
                          const anim::Pose& pose, const anim::Pose& camera_pose,
                          const FrameSettings& settings);

}  // namespace papilio::scene
