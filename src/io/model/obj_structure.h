#pragma once
// Internal to io/model: what assimp 5.2 opens beside an OBJ. An `mtllib`
// line names a material library by the rest of its line; when that cannot be
// opened, assimp falls back to the OBJ's own name with ".mtl".

#include <filesystem>
#include <string_view>
#include <vector>

#include "io/model/external_files.h"

namespace papilio::io::detail {

// The material libraries `obj_bytes` names, then the fallback, relative to the
// OBJ's folder. InputError "<source> ..." past kMaxExternalFiles.
std::vector<ExternalFile> obj_external_files(std::string_view obj_bytes,
                                             const std::filesystem::path& obj_path,
                                             const std::string& source);

}  // namespace papilio::io::detail
