#include "io/scene/scene_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "base/input_error.h"
#include "base/number_text.h"
#include "io/file/text_file.h"
#include "io/scene/scene_instances.h"
#include "io/scene/scene_keys.h"
#include "io/scene/scene_path.h"

namespace papilio::io {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

const SceneKey* find_key(std::string_view name) {
  for (const SceneKey& k : scene_key_table())
    if (k.name == name) return &k;
  return nullptr;
}

// Long user text is cut in messages: a 100 KB value need not come back twice.
std::string shortened(std::string text) {
  constexpr std::size_t kMaxShown = 80;
  if (text.size() > kMaxShown)
    text = text.substr(0, kMaxShown) + "... (" + std::to_string(text.size()) + " bytes)";
  return text;
}

std::string describe(const toml::node& n) {
  std::ostringstream s;
  if (n.is_string())
    s << '"' << *n.value<std::string>() << '"';
  else if (n.is_table())
    s << "a table";
  else if (n.is_array())
    s << "an array";
  else
    n.visit([&s](const auto& v) { s << v; });
  return shortened(s.str());
}

void apply_value(const std::string& key, const toml::node& value, std::string_view source,
                 SceneConfig& config) {
  const SceneKey* k = find_key(key);
  if (!k)
    throw InputError(toml_location(source, value) + ": unknown key '" + shortened(key) +
                     "' (did you mean '" + nearest_key(key) + "'?)");
  if (!k->apply(value, config))
    throw InputError(toml_location(source, value) + ": key '" + key + "' must be " + k->allowed +
                     ", got " + describe(value));
}

void apply_table(const toml::table& root, std::string_view source, SceneConfig& config) {
  for (const auto& [section, node] : root) {
    const std::string section_name(section.str());
    const toml::table* t = node.as_table();
    if (t && section_name == "path") {
      apply_path_section(*t, source, config);
      continue;
    }
    if (section_name == "butterfly_instance") {
      const toml::array* a = node.as_array();
      if (!a)
        throw InputError(toml_location(source, node) +
                         ": 'butterfly_instance' must be tables, written [[butterfly_instance]]");
      apply_instances(*a, source, config);
      continue;
    }
    if (!t)
      throw InputError(toml_location(source, node) + ": '" + section_name +
                       "' must be a section ([" + section_name + "]) of keys (did you mean '" +
                       nearest_key(section_name) + "'?)");
    // An empty section applies nothing, so a misspelt one would pass unseen.
    if (t->empty() && nearest_key(section_name).rfind(section_name + ".", 0) != 0)
      throw InputError(toml_location(source, node) + ": unknown section [" +
                       shortened(section_name) + "] (did you mean '" + nearest_key(section_name) +
                       "'?)");
    for (const auto& [key, value] : *t)
      apply_value(section_name + "." + std::string(key.str()), value, source, config);
  }
}

// toml++ recurses once per dotted-key part: a 70 KB header ([a.a.a...])
// overflows the stack. A bound on the line length bounds that depth (2,000
// parts parse fine); scene lines are short.
constexpr std::size_t kMaxSceneLineBytes = 4096;

void check_line_lengths(std::string_view text, std::string_view source) {
  std::size_t line = 1, start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    if (end - start > kMaxSceneLineBytes) {
      throw InputError(std::string(source) + ":" + std::to_string(line) + ": the line is " +
                       std::to_string(end - start) + " bytes long; scene lines are at most " +
                       std::to_string(kMaxSceneLineBytes));
    }
    start = end + 1;
    ++line;
  }
}

toml::table parse_toml(std::string_view text, std::string_view source) {
  check_line_lengths(text, source);
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << source << ':' << e.source().begin.line << ':' << e.source().begin.column
      << ": malformed TOML: " << e.description();
    throw InputError(s.str());
  }
}

// An override's value is read as TOML; anything that is not a TOML value is a bare string.
toml::table override_as_table(const SceneOverride& o) {
  toml::table t;
  if (o.is_string) {
    t.insert("v", o.value);
    return t;
  }
  if (o.value.find_first_of("\r\n") != std::string::npos)
    throw InputError(shortened(o.origin) +
                     ": the value holds a line break; give one TOML value on one line");
  try {
    toml::table parsed = toml::parse("v = " + o.value);
    const toml::node* v = parsed.get("v");
    if (v && parsed.size() == 1) {
      t.insert("v", *v);
      return t;
    }
  } catch (const toml::parse_error&) {
  }
  if (o.value.empty()) throw InputError(shortened(o.origin) + ": the value is empty");
  t.insert("v", o.value);
  return t;
}

SceneOverride parse_set_assignment(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + assignment +
                     "': expected section.key=value, e.g. stroke.phi_up_deg=15");
  return {assignment.substr(0, eq), assignment.substr(eq + 1), false, "--set " + assignment};
}

void apply_override(const SceneOverride& o, SceneConfig& config) {
  const toml::table t = override_as_table(o);
  apply_value(o.key, *t.get("v"), shortened(o.origin), config);
}

// [set]'s placing keys place a file: without one they would do nothing.
void check_set_keys(const SceneConfig& c, std::string_view source) {
  if (!c.set.file.empty()) return;
  const char* given = !c.set.nodes.empty()                ? "set.nodes"
                      : c.set.offset_m != glm::dvec3(0.0) ? "set.offset_m"
                      : c.set.yaw_deg != 0                ? "set.yaw_deg"
                      : c.set.scale != 1                  ? "set.scale"
                                                          : nullptr;
  if (given)
    throw InputError(std::string(source) + ": " + given +
                     " places a set, but set.file is not given (add set.file = \"garden.glb\")");
}

// Every butterfly starts above the ground, and every waypoint is above it.
void check_above_ground(const SceneConfig& c, std::string_view source) {
  const double ground_m = c.frame.environment.ground_height_m;
  const std::string where = std::string(source) + ": ";
  const std::string ground = "environment.ground_height_m = " + message_number(ground_m);
  auto check_path = [&](const plan::PathSpec& path, const std::string& table) {
    for (std::size_t k = 0; k < path.waypoints.size(); ++k)
      if (!(path.waypoints[k].position_m.y > ground_m))
        throw InputError(where + table + " waypoint " + std::to_string(k + 1) +
                         " at y = " + message_number(path.waypoints[k].position_m.y) +
                         " m is not above the "
                         "ground (" +
                         ground + "); raise it or lower the ground");
  };
  if (c.path) check_path(*c.path, "[path]");
  if (!c.instances.empty()) {
    for (const ButterflyInstance& b : c.instances) {
      if (!(b.start_m.y > ground_m))
        throw InputError(where + "butterfly_instance '" + b.name + "' starts at y = " +
                         message_number(b.start_m.y) + " m, not above the ground (" + ground +
                         "); raise its start_m or lower the ground");
      if (b.own_path) check_path(*b.own_path, "butterfly_instance '" + b.name + "' path");
    }
    return;
  }
  if (c.flock.count > 0) {
    if (!(-c.flock.scatter_y_m > ground_m))
      throw InputError(where + "flock.scatter_m's y = " + message_number(c.flock.scatter_y_m) +
                       " m scatters starts down to y = " + message_number(-c.flock.scatter_y_m) +
                       " m, not above the ground (" + ground +
                       "); lower the scatter or the ground");
    return;
  }
  if (ground_m < 0.0) return;
  throw InputError(where + ground +
                   " m is not below the butterfly's start at y = 0; the "
                   "ground must lie below it");
}

void validate_whole(const SceneConfig& c, std::string_view source) {
  check_above_ground(c, source);
  check_set_keys(c, source);
  const auto& s = c.flight.simulation;
  const double steps = s.duration_s / s.time_step_s;
  // Counts are bounded in double, before any conversion to an integer.
  if (!(steps <= kMaxSimulationSteps)) {
    std::ostringstream m;
    m << source << ": simulation.duration_s / simulation.time_step_s = " << steps
      << " steps; at most " << kMaxSimulationSteps << " are allowed (about a minute of computing)";
    throw InputError(m.str());
  }

  const double whole = std::round(steps);
  // MODEL.md §6 integrates a whole number of steps; 1e-9 s is the allowed slack.
  if (whole < 1 || std::abs(whole * s.time_step_s - s.duration_s) > 1e-9) {
    std::ostringstream m;
    m.precision(12);
    m << source << ": simulation.time_step_s = " << s.time_step_s
      << " must divide simulation.duration_s = " << s.duration_s
      << " into a whole number of steps (within 1e-9 s); it gives " << steps << " steps";
    throw InputError(m.str());
  }
}

}  // namespace

std::vector<std::string> scene_keys() {
  std::vector<std::string> names;
  for (const SceneKey& k : scene_key_table()) names.push_back(k.name);
  return names;
}

std::string nearest_key(std::string_view key) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const SceneKey& k : scene_key_table()) {
    // Compare with the whole key, and with its section when only a section was given.
    const std::string section = k.name.substr(0, k.name.find('.'));
    const std::size_t d = std::min(edit_distance(key, k.name), edit_distance(key, section));
    if (d < best_distance) best_distance = d, best = k.name;
  }
  return best;
}

namespace {

constexpr std::string_view kDefaultSource = "<embedded default scene>";

SceneConfig build_scene(std::optional<std::string_view> text, std::string_view source,
                        const std::vector<std::string>& set_assignments,
                        const std::vector<SceneOverride>& flag_overrides) {
  SceneConfig config;
  apply_table(parse_toml(default_scene_toml(), kDefaultSource), kDefaultSource, config);
  if (text) apply_table(parse_toml(*text, source), source, config);
  for (const std::string& assignment : set_assignments)
    apply_override(parse_set_assignment(assignment), config);
  for (const SceneOverride& o : flag_overrides) apply_override(o, config);
  validate_whole(config, set_assignments.empty() && flag_overrides.empty()
                             ? std::string(source)
                             : std::string(source) + " with command-line overrides");
  return config;
}

}  // namespace

SceneConfig parse_scene(std::string_view text, std::string_view source) {
  return build_scene(text, source, {}, {});
}

SceneConfig load_scene(const std::optional<std::filesystem::path>& file,
                       const std::vector<std::string>& set_assignments,
                       const std::vector<SceneOverride>& flag_overrides) {
  if (!file) return build_scene(std::nullopt, kDefaultSource, set_assignments, flag_overrides);
  const std::string text = read_text_file(*file, kMaxSceneFileBytes, "scene file");
  SceneConfig config = build_scene(text, file->string(), set_assignments, flag_overrides);
  config.source_dir = std::filesystem::absolute(*file).parent_path().string();
  return config;
}

}  // namespace papilio::io
