#pragma once
// Internal to io/model: what a glTF's JSON must be before assimp reads it.
// assimp 5.2 parses the JSON recursively (rapidjson), reads node children
// recursively, copies a child shared by two parents, and, when no glTF
// importer claims the file, tries every other importer on it.

#include <string>
#include <string_view>
#include <vector>

#include "io/model/external_files.h"

namespace papilio::io::detail {

// InputError "<source> ..." unless `json` parses, nests at most
// kMaxNestingDepth levels, says asset.version "2.x", and its node children
// form trees within the node limits (model_limits.h). Streams the JSON: a
// 1 GiB .gltf is not held twice. Returns the files its buffers and images
// name (data: URIs aside), at most kMaxExternalFiles.
std::vector<ExternalFile> check_gltf_structure(std::string_view json, const std::string& source);

}  // namespace papilio::io::detail
