#include "io/model/model_file_check.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "base/input_error.h"
#include "io/file/file_names.h"
#include "io/model/abandonable_call.h"
#include "io/model/model_formats.h"
#include "io/model/model_structure.h"

namespace papilio::io {
namespace {

// A model file is large but bounded; a larger one is not a butterfly.
constexpr std::uintmax_t kMaxModelFileBytes = std::uintmax_t{1} << 30;

// assimp 5.2 allocates what a GLB header claims before reading it: a 600-byte
// file claiming a 2 GB JSON chunk ran out of memory (found by the fuzzer).
// Check the header's lengths against the file first (glTF 2.0 §4.4).
// A file whose content is not what its extension says is refused too: assimp
// would then try every importer on it, and one of them reads past a buffer
// on a 66-byte non-GLB named .glb (found by the fuzzer).
void check_model_header(const std::filesystem::path& path, std::uintmax_t file_bytes,
                        const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[20] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  const std::string extension = lowercase_extension(path);
  const bool is_glb = in.gcount() >= 12 && std::memcmp(header, "glTF", 4) == 0;
  if (extension == ".glb" && !is_glb) {
    throw InputError(
        what + " " + path.string() +
        " is not a GLB (binary glTF starts with \"glTF\"); check the file or its extension");
  }
  if (extension == ".gltf") {
    std::size_t first = 0;
    while (first < static_cast<std::size_t>(in.gcount()) && std::isspace(header[first])) ++first;
    if (first == static_cast<std::size_t>(in.gcount()) || header[first] != '{') {
      throw InputError(what + " " + path.string() +
                       " is not a glTF (a JSON object); check the file or its extension");
    }
  }
  if (!is_glb) return;
  auto u32 = [&header](std::size_t at) {
    return std::uint32_t(header[at]) | std::uint32_t(header[at + 1]) << 8 |
           std::uint32_t(header[at + 2]) << 16 | std::uint32_t(header[at + 3]) << 24;
  };
  const std::uintmax_t total = u32(8);
  const std::uintmax_t json = in.gcount() >= 20 ? u32(12) : 0;
  if (total > file_bytes || json + 20 > file_bytes) {
    throw InputError(what + " " + path.string() + " is not a valid GLB: its header claims " +
                     std::to_string(std::max(total, json + 20)) + " bytes, the file has " +
                     std::to_string(file_bytes));
  }
}

}  // namespace

void check_model_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw InputError(what + " " + path.string() + " does not exist or is not a regular file");
  }
  const std::uintmax_t file_bytes = std::filesystem::file_size(path, error);
  if (error || file_bytes > kMaxModelFileBytes) {
    throw InputError(what + " " + path.string() + " is " + std::to_string(file_bytes) +
                     " bytes; a model file is at most " + std::to_string(kMaxModelFileBytes));
  }
  // Only formats whose structure is checked below reach assimp.
  check_model_extension(path, what, kModelExtensions);
  check_model_header(path, file_bytes, what);
  // A scan of a 1 GiB file takes seconds: abandonable, as the import is.
  detail::run_abandonable([path, what] { detail::check_model_structure(path, what); });
}

}  // namespace papilio::io
