#pragma once
// Internal: the GLSL files of shaders/, embedded at build time by
// cmake/embed_shaders.cmake (the definition is generated).

#include <string_view>

namespace papilio::render {

// Source of shaders/<file_name>; throws std::runtime_error if not embedded.
std::string_view shader_source(std::string_view file_name);

}  // namespace papilio::render
