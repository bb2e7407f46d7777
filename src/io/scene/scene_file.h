#pragma once
// Reading scene files (TOML): the embedded default, a user's file, then
// `--set section.key=value` overrides, each validated with the key's name.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/scene/scene_config.h"

namespace papilio::io {

// Bounds on what a scene may ask for. Steps, checked when it is loaded: the
// default run is 240,000 steps (20 ms); 1e9 is about 80 s. Frames, checked
// by what makes frames (render, export): 1e6 is 4.6 hours at 60 fps.
inline constexpr double kMaxSimulationSteps = physics::kMaxSimulationSteps;
inline constexpr double kMaxClipFrames = 1e6;
// A scene file is short text; anything larger is not one.
inline constexpr std::uintmax_t kMaxSceneFileBytes = 1 << 20;

// The embedded default scene: MODEL.md's table, as TOML text.
std::string_view default_scene_toml();

// One scene key set from the command line by a dedicated flag (`--fps 24`
// sets render.fps), validated by the key's own rule like any other value.
struct SceneOverride {
  std::string key;         // "section.key"
  std::string value;       // TOML value text (a bare word is a string), or the string itself
  bool is_string = false;  // take `value` as a string as it is (paths), not as TOML
  std::string origin;      // how the user gave it, for messages: "--fps 24"
};

// Builds the scene: defaults, then the file (if any), then the `--set
// section.key=value` assignments in order, then the flags' overrides.
// Throws InputError naming the file, line and column, or the key (and the
// flag that set it), and what is allowed.
SceneConfig load_scene(const std::optional<std::filesystem::path>& scene_file,
                       const std::vector<std::string>& set_assignments = {},
                       const std::vector<SceneOverride>& flag_overrides = {});

// Parses TOML text as if it were a scene file called source_name.
SceneConfig parse_scene(std::string_view toml_text, std::string_view source_name);

// All valid dotted keys, in the order of the documentation.
std::vector<std::string> scene_keys();

// The valid key closest to a misspelt one (Levenshtein distance).
std::string nearest_key(std::string_view key);

}  // namespace papilio::io
