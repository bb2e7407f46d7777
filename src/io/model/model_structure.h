#pragma once
// Internal to io/model: a model file's structure checked against
// model_limits.h in the way its format needs (by extension), before assimp
// reads it: glTF and GLB (JSON nesting, node trees, version), Collada (XML
// nesting, node trees through instance_node), FBX (record nesting, Model
// trees), PLY (a header that ends). OBJ and STL have no hierarchy to check.
// The files a glTF or OBJ names for assimp to open must be regular files.

#include <filesystem>
#include <string>

namespace papilio::io::detail {

// InputError "<what> <path>: ..." naming what was found and the limit.
void check_model_structure(const std::filesystem::path& path, const std::string& what);

}  // namespace papilio::io::detail
