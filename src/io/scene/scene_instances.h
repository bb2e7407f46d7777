#pragma once
// [[butterfly_instance]] tables (docs/flocks.md): butterflies placed one by
// one, each the scene's butterfly with its own
//   [[butterfly_instance]]
//   name = "lead"                  # optional; unique, 1-32 of [A-Za-z0-9_-]; its nodes' prefix
//   start_m = [0.0, 0.0, 0.0]      # where it starts, at rest
//   heading_deg = 0                # 0 flies along +z, 90 along +x
//   phase = 0.25                   # its stroke runs ahead by this share of a period
//   mass_kg, wing_length_m, wing_width_m, frequency_hz   # optional, else the scene's
// Each is trimmed to level flight for its own parameters and phase.

#include <string_view>

#include <toml++/toml.h>

#include "io/scene/scene_config.h"

namespace papilio::io {

inline constexpr std::size_t kMaxButterflyInstances = 10000;  // as flock.count

// InputError naming source:line:column, the table and key, and what is allowed.
void apply_instances(const toml::array& tables, std::string_view source, SceneConfig& config);

}  // namespace papilio::io
