#pragma once
// Everything a scene file sets (DESIGN.md "Scene file"), as plain structs.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "physics/flock.h"
#include "physics/params.h"
#include "plan/path.h"
#include "scene/frame_builder.h"

namespace papilio::io {

// One [[butterfly_instance]] (docs/flocks.md): the scene's butterfly with
// its own name, start, heading, stroke phase and, where given, parameters.
struct ButterflyInstance {
  std::string name;
  glm::dvec3 start_m{0.0};
  double heading_deg = 0;  // ψ: 0 flies along +z, 90 along +x
  double phase = 0;        // of a stroke period
  std::optional<double> mass_kg, wing_length_m, wing_width_m, frequency_hz;
  // path = "scene": the scene's [path] shifted by start_m; or its own
  // [butterfly_instance.path], waypoints where to be in the world. Neither: it cruises.
  bool scene_path = false;
  std::optional<plan::PathSpec> own_path;
  std::string model_file;  // its own model (relative to the scene's folder); empty: the scene's
};

// [render]: how frames are made (command-line options override these).
// render.passes: the layers of an EXR frame (docs/outputs.md).
struct RenderPasses {
  bool beauty = true, depth = false, motion = false, cryptomatte = false;
  bool vector =
      false;           // Blender's 4-channel Vector: motion from the previous frame and to the next
  bool given = false;  // set in the scene or by --set (only EXR output takes it)
};

struct RenderConfig {
  int width_px = 1280;
  int height_px = 720;
  double fps = 60;
  int msaa = 4;
  double time_scale = 1;  // > 1: slow motion (4 shows the 10 Hz beat at 2.5 Hz)
  bool transparent = false;
  int motion_blur_samples = 0;    // 0 or 1: off
  double shutter_fraction = 0.5;  // of the frame interval
  double pitch_smoothing_s = 0;   // 0: φ switches sharply, as in the physics
  std::string output = "renders/default/frame_####.png";  // .mp4 .webm .mov: one video
  int video_crf = 18;            // H.264 / VP9 constant quality (lower: better, larger)
  bool video_crf_given = false;  // set by the scene or a flag: refused where nothing takes it
  RenderPasses passes;
  bool exr_dwaa = false;  // render.exr_compression: "zip" (lossless) or "dwaa"
  bool exr_compression_given = false;
};

// [model]: which mesh, and which of its nodes the animation drives.
struct ModelConfig {
  std::string file;  // empty: the bundled assets/butterfly.glb
  std::string body_node = "body";
  std::string left_wing_node = "wing_left";
  std::string right_wing_node = "wing_right";
};

// [set]: the artist's set (docs/set.md), solid to the planner; its file is
// read when the clip is set up, relative to source_dir.
struct SetConfig {
  std::string file;                // empty: no set
  std::vector<std::string> nodes;  // empty: every node; else these and what lies below them
  glm::dvec3 offset_m{0.0};        // placed: scaled, turned by yaw_deg about +y, then offset
  double yaw_deg = 0;
  double scale = 1;
};

struct SceneConfig {
  physics::FlightParams flight;
  RenderConfig render;
  ModelConfig model;
  scene::FrameSettings frame;          // [camera] and [environment]
  std::optional<bool> trail;           // unset: drawn for the side camera only
  std::optional<plan::PathSpec> path;  // [path]: a flight to plan (docs/planner.md)
  // [path] file (and node): a guide, read when the path is planned
  // (io/guide/guide_file.h); relative to source_dir.
  std::string path_guide_file, path_guide_node;
  // [camera] file and node: an animated camera (camera.mode "file"), read by
  // the clip set-up (io/model/camera_import.h); relative to source_dir.
  std::string camera_file, camera_node = "Camera";
  // air.wind_file: a wind time series (io/wind/wind_file.h), read into
  // flight.air.wind.series when the flight is set up; relative to source_dir.
  std::string wind_file;
  // [flock]: count > 0 makes that many butterflies from this one (physics/flock.h).
  physics::FlockParams flock;
  // flock.tint_variation: each member's colour within 1 ± this (scene/cast.h).
  double flock_tint_variation = 0.15;
  // [[butterfly_instance]]: butterflies placed one by one (io/scene/scene_instances.h).
  std::vector<ButterflyInstance> instances;
  SetConfig set;
  std::string source_dir;  // folder of the scene file, for relative paths
};

// A file the scene names, as the scene's own folder resolves a relative one.
inline std::filesystem::path beside_scene(const SceneConfig& scene,
                                          const std::filesystem::path& file) {
  if (file.is_relative() && !scene.source_dir.empty())
    return std::filesystem::path(scene.source_dir) / file;
  return file;
}

}  // namespace papilio::io
