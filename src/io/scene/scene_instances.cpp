#include "io/scene/scene_instances.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "base/input_error.h"
#include "io/file/file_names.h"
#include "io/scene/scene_path.h"

namespace papilio::io {
namespace {

constexpr double kMaxCoordinateM = 1e4;
// Short enough that NAME_node stays within Blender's 63-byte object names.
constexpr std::size_t kMaxNameBytes = 32;

double number(const toml::node& n, const std::string& key, double lo, double hi, bool lo_open,
              std::string_view source) {
  return toml_number(n, key, lo, hi, source, lo_open);
}

// Names become node names in exports, .chan file names and EXR matte names:
// plain ASCII, starting with a letter or digit (a command line's option
// otherwise), and none an export's own name.
bool plain_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameBytes ||
      !std::isalnum(static_cast<unsigned char>(name.front())))
    return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

bool reserved_name(const std::string& name) {
  for (const char* r : {"camera", "flock", "flight", "papilio_flight", "render_camera", "root"})
    if (name == r) return true;
  return false;
}

ButterflyInstance read_instance(const toml::table& t, std::size_t index, std::string_view source) {
  ButterflyInstance b;
  char default_name[48];
  std::snprintf(default_name, sizeof default_name, "butterfly_%02zu", index + 1);
  b.name = default_name;
  const std::string table = "butterfly_instance[" + std::to_string(index + 1) + "]";
  for (const auto& [key, value] : t) {
    const std::string k(key.str());
    const std::string full = table + "." + k;
    if (k == "name") {
      const std::optional<std::string> text = value.value<std::string>();
      if (!text || !plain_name(*text) || reserved_name(*text))
        throw InputError(toml_location(source, value) + ": key '" + full +
                         "' must be 1 to 32 letters, digits, '_' or '-', starting with a letter "
                         "or digit, and none of camera, flock, flight, papilio_flight, "
                         "render_camera, root (an export's own names)");
      b.name = *text;
    } else if (k == "start_m") {
      const toml::array* a = value.as_array();
      if (!a || a->size() != 3)
        throw InputError(toml_location(source, value) + ": key '" + full +
                         "' must be an array of 3 numbers [x, y, z] in metres");
      for (std::size_t c = 0; c < 3; ++c)
        b.start_m[static_cast<int>(c)] =
            number(*a->get(c), full, -kMaxCoordinateM, kMaxCoordinateM, false, source);
    } else if (k == "heading_deg") {
      b.heading_deg = number(value, full, -360, 360, false, source);
    } else if (k == "phase") {
      b.phase = number(value, full, 0, 1, false, source);
    } else if (k == "mass_kg") {
      b.mass_kg = number(value, full, 0, 1, true, source);
    } else if (k == "wing_length_m") {
      b.wing_length_m = number(value, full, 0, 1, true, source);
    } else if (k == "wing_width_m") {
      b.wing_width_m = number(value, full, 0, 1, true, source);
    } else if (k == "frequency_hz") {
      b.frequency_hz = number(value, full, 0.1, 1000, false, source);
    } else if (k == "model_file") {
      const std::optional<std::string> text = value.value<std::string>();
      if (!text || text->empty() || text->size() > 4096)
        throw InputError(toml_location(source, value) + ": key '" + full +
                         "' must be a non-empty string of at most 4096 bytes (a .glb, .gltf "
                         "or .fbx with the scene's [model] node names)");
      b.model_file = *text;
    } else if (k == "path") {
      if (const toml::table* own = value.as_table()) {
        b.own_path = read_waypoint_path(*own, table + ".path", source);
      } else if (value.value<std::string>() == "scene") {
        b.scene_path = true;
      } else {
        throw InputError(toml_location(source, value) + ": key '" + full +
                         "' must be \"scene\" (the scene's [path] shifted by start_m) or a "
                         "table of its own waypoints, written [butterfly_instance.path]");
      }
    } else {
      throw InputError(toml_location(source, value) + ": unknown key '" + full +
                       "' (an instance has name, start_m, heading_deg, phase, mass_kg, "
                       "wing_length_m, wing_width_m, frequency_hz, model_file and path)");
    }
  }
  return b;
}

}  // namespace

void apply_instances(const toml::array& tables, std::string_view source, SceneConfig& config) {
  if (!tables.is_array_of_tables())
    throw InputError(toml_location(source, tables) +
                     ": 'butterfly_instance' must be tables, written [[butterfly_instance]]");
  if (tables.size() > kMaxButterflyInstances)
    throw InputError(toml_location(source, tables) + ": " + std::to_string(tables.size()) +
                     " butterfly instances; at most " + std::to_string(kMaxButterflyInstances));
  config.instances.clear();
  // Unique ignoring case: their .chan files would collide on a case-insensitive disk.
  std::map<std::string, std::string> names;  // lowercase -> as written
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const toml::table& t = *tables.get(i)->as_table();
    ButterflyInstance b = read_instance(t, i, source);
    const auto [earlier, added] = names.emplace(lowercase_ascii(b.name), b.name);
    if (!added)
      throw InputError(toml_location(source, t) + ": butterfly_instance[" + std::to_string(i + 1) +
                       "] is named '" + b.name + "' as an earlier one ('" + earlier->second +
                       "'); names are unique, ignoring case (they name files)");
    config.instances.push_back(std::move(b));
  }
}

}  // namespace papilio::io
