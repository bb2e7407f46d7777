#include "io/model/model_formats.h"

#include <algorithm>

#include "base/input_error.h"
#include "io/file/file_names.h"

namespace papilio::io {
namespace {

// ".glb, .gltf or .fbx"
std::string spoken_list(std::span<const std::string_view> allowed) {
  std::string out;
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    if (i > 0) out += i + 1 == allowed.size() ? " or " : ", ";
    out += allowed[i];
  }
  return out;
}

}  // namespace

void check_model_extension(const std::filesystem::path& path, const std::string& what,
                           std::span<const std::string_view> allowed) {
  const std::string extension = lowercase_extension(path);
  if (std::find(allowed.begin(), allowed.end(), extension) != allowed.end()) return;
  const std::string found =
      extension.empty() ? std::string("has no extension") : "is a '" + extension + "' file";
  throw InputError(what + " " + path.string() + " " + found + "; a " + what + " is " +
                   spoken_list(allowed));
}

}  // namespace papilio::io
