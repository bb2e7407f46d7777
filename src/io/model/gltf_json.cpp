#include "io/model/gltf_json.h"

#include <cstdint>

#include "base/input_error.h"

namespace papilio::io::detail {
namespace {

std::uint32_t u32_at(std::string_view bytes, std::size_t at) {
  const auto byte = [&](std::size_t i) { return std::uint32_t(std::uint8_t(bytes[at + i])); };
  return byte(0) | byte(1) << 8 | byte(2) << 16 | byte(3) << 24;  // little-endian
}

constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"

}  // namespace

std::string_view gltf_json_of(std::string_view file_bytes, bool glb, const std::string& source) {
  if (!glb) return file_bytes;
  if (file_bytes.size() < 20 || file_bytes.substr(0, 4) != "glTF")
    throw InputError(source +
                     " is not a GLB: binary glTF starts with \"glTF\" and a 20-byte header");
  const std::uint64_t length = u32_at(file_bytes, 12);
  if (u32_at(file_bytes, 16) != kJsonChunk || 20 + length > file_bytes.size())
    throw InputError(source + " is not a valid GLB: its first chunk must be JSON and lie within " +
                     "the file (" + std::to_string(file_bytes.size()) + " bytes)");
  return file_bytes.substr(20, length);
}

}  // namespace papilio::io::detail
