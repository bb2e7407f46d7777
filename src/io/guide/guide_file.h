#pragma once
// A guide for the planner (docs/planner.md): timed positions as a
// DCC tool exports them. Either a CSV with columns t,x,y,z (seconds, metres;
// any order, more columns ignored), or the animated translation of a named
// node in a glTF/GLB/FBX file read through assimp (an animator keys an empty
// named "Guide" in Blender and exports it).

#include <filesystem>
#include <string>
#include <vector>

#include "plan/path.h"

namespace papilio::io {

// InputError naming the file, line or node, and what is allowed.
std::vector<plan::GuideKey> parse_guide_csv(std::string_view text, std::string_view source);
std::vector<plan::GuideKey> read_guide_csv(const std::filesystem::path& file);

// The node's world position at each of its own translation keys: its keyed
// local translation under its parents' transforms (animated ones evaluated at
// that time, LINEAR between keys as glTF samples them).
std::vector<plan::GuideKey> read_guide_node(const std::filesystem::path& file,
                                            const std::string& node);

// By extension, case aside: .csv is read as CSV (node must be empty), .glb,
// .gltf and .fbx as a model file's node; InputError naming these otherwise.
std::vector<plan::GuideKey> read_guide(const std::filesystem::path& file, const std::string& node);

}  // namespace papilio::io
