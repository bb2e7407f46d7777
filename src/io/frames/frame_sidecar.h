#pragma once
// Per-frame metadata for compositing (render --sidecar): the camera's
// intrinsics and extrinsics, the body and wing transforms and the physics
// state at the frame, so a tracker or a Nuke script can match the butterfly.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "anim/track.h"
#include "io/frames/frame_pattern.h"
#include "scene/draw_list.h"

namespace papilio::io {

// One of a flock's butterflies in a frame (docs/flocks.md).
struct SidecarButterfly {
  std::string name;  // flock_0007: its node tree's name in an export
  double scale = 1;  // its size, the model's = 1
  glm::mat4 body_to_world{1.0f};
  glm::mat4 left_wing_to_world{1.0f};
  glm::mat4 right_wing_to_world{1.0f};
  anim::Pose pose;
};

struct FrameSidecar {
  std::int64_t frame = 0;
  std::string image;  // file name of the frame's PNG
  int width_px = 0, height_px = 0;
  scene::CameraView camera;
  glm::mat4 body_to_world{1.0f};
  glm::mat4 left_wing_to_world{1.0f};
  glm::mat4 right_wing_to_world{1.0f};
  anim::Pose pose;
  // A flock: every butterfly, listed as "butterflies" instead of the one
  // butterfly's transforms and physics (pose then only gives the time).
  std::vector<SidecarButterfly> flock;
};

nlohmann::ordered_json sidecar_json(const FrameSidecar& s);

// The clip file: conventions once, then one entry per frame.
nlohmann::ordered_json clip_sidecar_json(const std::vector<FrameSidecar>& frames, double fps,
                                         double time_scale);

// Next to a frame: the image path with its extension replaced by .json.
std::filesystem::path sidecar_path_for(const std::filesystem::path& image_path);

// The one-file sidecar of a clip: the pattern with its '#' run replaced by
// "clip", as .json (renders/x/frame_####.png -> renders/x/frame_clip.json).
std::filesystem::path clip_sidecar_path_for(const FramePattern& pattern);

void write_json_atomically(const std::filesystem::path& path, const nlohmann::ordered_json& json);

}  // namespace papilio::io
