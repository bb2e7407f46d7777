#pragma once
// --scene and --set, shared by every command that reads a scene.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/scene_file.h"

namespace papilio::cli {

struct SceneOptions {
  std::string scene_file;          // empty: the embedded default
  std::vector<std::string> overrides;
};

inline void add_scene_options(CLI::App& command, SceneOptions& o) {
  command.add_option("--scene", o.scene_file, "Scene file (TOML); default: the paper's flight");
  command.add_option("--set", o.overrides, "Override a scene key: section.key=value (repeatable)")
      ->take_all();
}

inline io::SceneConfig load_scene(const SceneOptions& o) {
  std::optional<std::filesystem::path> file;
  if (!o.scene_file.empty()) file = o.scene_file;
  return io::load_scene(file, o.overrides);
}

}  // namespace papilio::cli
