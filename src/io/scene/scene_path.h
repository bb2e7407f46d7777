#pragma once
// The scene's [path] (docs/planner.md): waypoints the planner flies.
//   [path]
//   cruise_speed_m_s = 2.0            # optional
//   [[path.waypoint]]
//   position_m = [0.0, 1.0, 4.0]      # x, y, z
//   time_s = 2.0                      # optional
//   hover_s = 1.5                     # optional
//   speed_m_s = 2.0                   # optional
// or a guide instead of waypoints:
//   [path]
//   file = "guide.glb"                # or guide.csv with columns t,x,y,z
//   node = "Guide"                    # the animated node (glTF/FBX only)

#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "io/scene/scene_config.h"

namespace papilio::io {

// "source:line:column" of a TOML node, for messages (just source when it has no position).
std::string toml_location(std::string_view source, const toml::node& n);

// A number in [lo, hi] (or (lo, hi] when lo_open); InputError naming
// source:line:column and the key otherwise.
double toml_number(const toml::node& n, std::string_view key, double lo, double hi,
                   std::string_view source, bool lo_open);

// [[TABLE.waypoint]] tables (`table` as the file spells it, for messages).
std::vector<plan::Waypoint> read_waypoints(const toml::node& value, const std::string& table,
                                           std::string_view source);

// A path of waypoints only (an instance's own, docs/flocks.md): cruise_speed_m_s
// and [[TABLE.waypoint]].
plan::PathSpec read_waypoint_path(const toml::table& section, const std::string& table,
                                  std::string_view source);

// InputError naming source:line:column, the key and what is allowed.
void apply_path_section(const toml::table& section, std::string_view source, SceneConfig& config);

}  // namespace papilio::io
