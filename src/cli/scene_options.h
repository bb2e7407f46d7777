#pragma once
// --scene and --set, shared by every command that reads a scene, and the
// dedicated flags (--fps, --size, ...) that set one scene key each. A flag's
// value is checked by its key's rule when the scene loads, so each value is
// validated once, with one message, whichever way it was given.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/scene/scene_file.h"

namespace papilio::cli {

struct SceneOptions {
  std::string scene_file;                // empty: the embedded default
  std::vector<std::string> overrides;    // --set section.key=value, in order
  std::vector<io::SceneOverride> flags;  // the command's own flags, in order
};

inline void add_scene_options(CLI::App& command, SceneOptions& o) {
  command.add_option("--scene", o.scene_file, "Scene file (TOML); default: the paper's flight");
  command.add_option("--set", o.overrides, "Override a scene key: section.key=value (repeatable)")
      ->take_all();
}

// `--flag VALUE` sets scene key `key`. A string key (a path, a camera mode)
// takes the text as it is; other keys read it as a TOML value.
inline CLI::Option* add_key_option(CLI::App& command, SceneOptions& o, const std::string& flag,
                                   const std::string& key, const std::string& help,
                                   bool is_string = false) {
  return command.add_option_function<std::string>(
      flag,
      [&o, flag, key, is_string](const std::string& value) {
        o.flags.push_back({key, value, is_string, flag + " " + value});
      },
      help);
}

// `--flag` (no value) sets boolean scene key `key` to true.
inline CLI::Option* add_key_flag(CLI::App& command, SceneOptions& o, const std::string& flag,
                                 const std::string& key, const std::string& help) {
  return command.add_flag_function(
      flag,
      [&o, flag, key](std::int64_t) {
        o.flags.push_back({key, "true", false, flag});
      },
      help);
}

// The scene as the command line gave it, for a flight cache's identity
// (clip/cast_cache.h): the file, then every --set and flag as key=value.
inline std::vector<std::string> source_overrides(const SceneOptions& o) {
  std::vector<std::string> all = o.overrides;
  for (const io::SceneOverride& f : o.flags) all.push_back(f.key + "=" + f.value);
  return all;
}

inline CLI::Option* add_cache_option(CLI::App& command, std::string& cache_file) {
  return command.add_option("--cache", cache_file,
                            "Take the planned and flown cast from this flight cache (made by "
                            "`papilio simulate --cache`): nothing is planned or flown");
}

inline CLI::Option* add_controls_option(CLI::App& command, std::string& controls_file) {
  return command.add_option("--controls", controls_file,
                            "Replay a control schedule (CSV from `papilio plan`, "
                            "docs/planner.md \"Control schedules\")");
}

inline CLI::Option* add_allow_misses_flag(CLI::App& command, bool& allow_misses) {
  return command.add_flag("--allow-misses", allow_misses,
                          "Fly a planned [path] even when it misses a waypoint by more than 5 cm");
}

inline io::SceneConfig load_scene(const SceneOptions& o) {
  std::optional<std::filesystem::path> file;
  if (!o.scene_file.empty()) file = o.scene_file;
  return io::load_scene(file, o.overrides, o.flags);
}

}  // namespace papilio::cli
