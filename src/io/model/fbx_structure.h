#pragma once
// Internal to io/model: what an FBX file (ASCII or binary) must be before
// assimp reads it. assimp 5.2 parses nested records recursively and builds
// the node tree by following Model connections from the root, recursively and
// with no cycle check.

#include <string>
#include <string_view>

namespace papilio::io::detail {

// InputError "<source>: ..." when records nest deeper than kMaxNestingDepth,
// or the Model nodes that object-object connections (C: "OO", child, parent)
// hang below the root (id 0) and each other have a cycle or pass the node
// limits (model_limits.h).
void check_fbx_structure(std::string_view file_bytes, const std::string& source);

}  // namespace papilio::io::detail
