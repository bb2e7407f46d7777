#pragma once
// What `render` and `export` both derive from a scene, so the two line up by
// construction: the flight, the clip's frames, the bound model, the bake and
// the camera's frame settings.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "anim/bake.h"
#include "cli/frame_range.h"
#include "io/scene/scene_config.h"
#include "scene/frame_builder.h"
#include "scene/model.h"

namespace papilio::cli {

// The model file a scene names, resolved against the scene's folder, or the bundled asset.
std::filesystem::path model_path(const io::SceneConfig& scene);

struct BoundModel {
  std::filesystem::path file;
  scene::Model model;
  scene::ModelBinding binding;
};

// Loads the scene's model and finds its body and wing nodes (InputError otherwise).
BoundModel load_bound_model(const io::SceneConfig& scene);

// The frames a render asks for (a --frames list, or the whole clip), ascending,
// checked against the clip.
std::vector<std::int64_t> clip_frames(const io::SceneConfig& scene,
                                      const physics::FlightModel& flight,
                                      const std::optional<std::string>& frames);

// The one range an export keys (A-B without a step, or the whole clip), checked against the clip.
FrameRange clip_frame_range(const io::SceneConfig& scene, const physics::FlightModel& flight,
                            const std::optional<std::string>& frames);

// [render]'s timing and pose options for frames first..last.
anim::BakeOptions bake_options(const io::RenderConfig& render, std::int64_t first,
                               std::int64_t last);

// [camera] and [environment] with what [render], the stroke and the model
// imply (the cameras frame the model's own wingspan).
scene::FrameSettings frame_settings(const io::SceneConfig& scene, const BoundModel& model);

}  // namespace papilio::cli
