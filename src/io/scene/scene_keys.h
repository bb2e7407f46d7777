#pragma once
// The table of scene keys: name, what it accepts, and where it goes.
// One entry per key keeps the documentation, validation and nearest-key
// suggestions in one place.

#include <functional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "io/scene/scene_config.h"

namespace papilio::io {

struct SceneKey {
  std::string name;     // "section.key"
  std::string allowed;  // human description of the allowed values
  // Applies the value; returns false if it is not allowed (wrong type or range).
  std::function<bool(const toml::node&, SceneConfig&)> apply;
};

const std::vector<SceneKey>& scene_key_table();

}  // namespace papilio::io
