#pragma once
// Internal to io/model: the JSON of a glTF file, for what papilio reads from
// it beside assimp (the structure check, a camera's field of view).

#include <string>
#include <string_view>

namespace papilio::io::detail {

// All of a .gltf; a .glb's first chunk, which glTF 2.0 §4.4 requires to be
// the JSON. InputError "<source> ..." when a .glb's header or first chunk is
// not that.
std::string_view gltf_json_of(std::string_view file_bytes, bool glb, const std::string& source);

}  // namespace papilio::io::detail
