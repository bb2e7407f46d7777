#pragma once
// Versions of the libraries io/ wraps, for `papilio info`.

#include <string>

namespace papilio::io {

std::string assimp_version();

}  // namespace papilio::io
