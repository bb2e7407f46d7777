#include "io/scene/scene_path.h"

#include <cmath>
#include <sstream>

#include "base/input_error.h"

namespace papilio::io {
namespace {

// A butterfly's shot is metres to tens of metres; 10 km bounds any sane scene.
constexpr double kMaxCoordinateM = 1e4;
constexpr std::size_t kMaxNameBytes = 4096;

}  // namespace

double toml_number(const toml::node& n, std::string_view key, double lo, double hi,
                   std::string_view source, bool lo_open) {
  const std::optional<double> v = n.value<double>();
  if (!v || !std::isfinite(*v) || (lo_open ? *v <= lo : *v < lo) || *v > hi) {
    std::ostringstream s;
    s << toml_location(source, n) << ": key '" << key << "' must be a number in "
      << (lo_open ? "(" : "[") << lo << ", " << hi << "]";
    throw InputError(s.str());
  }
  return *v;
}

namespace {

double number(const toml::node& n, std::string_view key, double lo, double hi,
              std::string_view source, bool lo_open) {
  return toml_number(n, key, lo, hi, source, lo_open);
}

plan::Waypoint read_waypoint(const toml::table& t, const std::string& table, std::size_t index,
                             std::string_view source) {
  plan::Waypoint w;
  bool have_position = false;
  const std::string name = table + ".waypoint[" + std::to_string(index + 1) + "]";
  for (const auto& [key, value] : t) {
    const std::string k(key.str());
    const std::string full = name + "." + k;
    if (k == "position_m") {
      const toml::array* a = value.as_array();
      if (!a || a->size() != 3)
        throw InputError(toml_location(source, value) + ": key '" + full +
                         "' must be an array of 3 numbers [x, y, z] in metres");
      for (std::size_t c = 0; c < 3; ++c)
        w.position_m[static_cast<int>(c)] =
            number(*a->get(c), full, -kMaxCoordinateM, kMaxCoordinateM, source, false);
      have_position = true;
    } else if (k == "time_s") {
      w.time_s = number(value, full, 0, plan::kMaxPathDurationS, source, true);
    } else if (k == "speed_m_s") {
      w.speed_m_s = number(value, full, 0, 100, source, true);
    } else if (k == "hover_s") {
      w.hover_s = number(value, full, 0, plan::kMaxPathDurationS, source, false);
    } else {
      throw InputError(toml_location(source, value) + ": unknown key '" + full +
                       "' (a waypoint has position_m, time_s, speed_m_s and hover_s)");
    }
  }
  if (!have_position)
    throw InputError(toml_location(source, t) + ": " + name + " needs position_m = [x, y, z]");
  return w;
}

}  // namespace

std::vector<plan::Waypoint> read_waypoints(const toml::node& value, const std::string& table,
                                           std::string_view source) {
  const toml::array* a = value.as_array();
  if (!a || !a->is_array_of_tables())
    throw InputError(toml_location(source, value) + ": '" + table +
                     ".waypoint' must be tables, written [[" + table + ".waypoint]]");
  if (a->size() > plan::kMaxWaypoints)
    throw InputError(toml_location(source, value) + ": " + std::to_string(a->size()) +
                     " waypoints; at most " + std::to_string(plan::kMaxWaypoints));
  std::vector<plan::Waypoint> waypoints;
  for (std::size_t i = 0; i < a->size(); ++i)
    waypoints.push_back(read_waypoint(*a->get(i)->as_table(), table, i, source));
  return waypoints;
}

plan::PathSpec read_waypoint_path(const toml::table& section, const std::string& table,
                                  std::string_view source) {
  plan::PathSpec path;
  path.source = std::string(source) + " [" + table + "]";
  for (const auto& [key, value] : section) {
    const std::string k(key.str());
    if (k == "cruise_speed_m_s") {
      path.cruise_speed_m_s = number(value, table + ".cruise_speed_m_s", 0, 100, source, true);
    } else if (k == "clearance_m") {
      path.clearance_m = number(value, table + ".clearance_m", 0, 1, source, false);
    } else if (k == "waypoint") {
      path.waypoints = read_waypoints(value, table, source);
    } else {
      throw InputError(toml_location(source, value) + ": unknown key '" + table + "." + k +
                       "' (an instance's own path has cruise_speed_m_s, clearance_m and [[" +
                       table + ".waypoint]])");
    }
  }
  if (path.waypoints.empty())
    throw InputError(toml_location(source, section) + ": [" + table + "] needs at least one [[" +
                     table + ".waypoint]]");
  return path;
}

std::string toml_location(std::string_view source, const toml::node& n) {
  std::ostringstream s;
  s << source;
  const auto& b = n.source().begin;
  if (b.line > 0) s << ':' << b.line << ':' << b.column;
  return s.str();
}

void apply_path_section(const toml::table& section, std::string_view source, SceneConfig& config) {
  plan::PathSpec path = config.path.value_or(plan::PathSpec{});
  path.source = std::string(source) + " [path]";
  bool has_file = false, has_speed = false;
  for (const auto& [key, value] : section) {
    const std::string k(key.str());
    if (k == "cruise_speed_m_s") {
      path.cruise_speed_m_s = number(value, "path.cruise_speed_m_s", 0, 100, source, true);
    } else if (k == "clearance_m") {
      path.clearance_m = number(value, "path.clearance_m", 0, 1, source, false);
    } else if (k == "file" || k == "node") {
      const std::optional<std::string> text = value.value<std::string>();
      if (!text || text->empty() || text->size() > kMaxNameBytes)
        throw InputError(toml_location(source, value) + ": key 'path." + k +
                         "' must be a non-empty string of at most " +
                         std::to_string(kMaxNameBytes) + " bytes" +
                         (k == "file" ? " (a guide: .csv with columns t,x,y,z, or .glb/.gltf/.fbx)"
                                      : " (the animated node of a glTF/FBX guide)"));
      (k == "file" ? config.path_guide_file : config.path_guide_node) = *text;
      if (k == "file") has_file = true;
    } else if (k == "waypoint") {
      path.waypoints = read_waypoints(value, "path", source);
    } else {
      throw InputError(toml_location(source, value) + ": unknown key 'path." + k +
                       "' ([path] has cruise_speed_m_s, clearance_m and [[path.waypoint]], or file "
                       "and node)");
    }
    if (k == "cruise_speed_m_s") has_speed = true;
  }
  if (has_file && !path.waypoints.empty())
    throw InputError(std::string(source) +
                     ": [path] has a guide file or [[path.waypoint]], not both");
  if (has_file && has_speed)
    throw InputError(
        std::string(source) +
        ": [path] cruise_speed_m_s is for waypoints; a guide file's keys set the speed");
  if (!config.path_guide_node.empty() && config.path_guide_file.empty())
    throw InputError(std::string(source) + ": [path] node names a node of a guide file; add file");
  if (path.waypoints.empty() && config.path_guide_file.empty())
    throw InputError(std::string(source) +
                     ": [path] needs at least one [[path.waypoint]], or file = \"guide.csv\"");
  config.path = std::move(path);
}

}  // namespace papilio::io
