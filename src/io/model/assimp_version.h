#pragma once
// The version of assimp papilio is linked with, for `papilio info`: only
// io/ includes assimp.

#include <string>

namespace papilio::io {

std::string assimp_version();

}  // namespace papilio::io
