#include "io/model/assimp_version.h"

#include <assimp/version.h>

namespace papilio::io {

std::string assimp_version() {
  return std::to_string(aiGetVersionMajor()) + "." + std::to_string(aiGetVersionMinor()) + "." +
         std::to_string(aiGetVersionPatch());
}

}  // namespace papilio::io
