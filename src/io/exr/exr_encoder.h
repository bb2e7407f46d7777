#pragma once
// One multi-layer OpenEXR file in memory, Blender's OPEN_EXR_MULTILAYER way:
// a single scanline part whose channel names carry the layers ("R" ... "A",
// "Z", "motion.u", "CryptoObject00.R", ...). Each channel is given as floats
// in the caller's buffers (interleaved as they were read back) and stored as
// half or full float. String, float and matrix attributes go into the header.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace papilio::io {

// zip (zlib over 16 scanlines) is the default; dwaa is lossy on the half
// colour channels only. The other lossless codecs of OpenEXR 3.1, for
// comparison (tests/bench/exr_encode_bench.cpp, docs/performance.md#exr-codecs):
// piz (wavelet + Huffman over 32 scanlines), rle (run lengths), zips (zlib
// over one scanline) and none (stored as is).
enum class ExrCompression { zip, dwaa, piz, rle, zips, none };

// OpenEXR's own name of each ("zip", "dwaa", "piz", "rle", "zips", "none").
const char* exr_compression_name(ExrCompression compression);

struct ExrChannel {
  std::string name;
  bool full_float = false;       // FLOAT (32 bit) in the file; else HALF
  const float* first = nullptr;  // the value at pixel (0, 0), top row first
  std::size_t pixel_stride = 1;  // floats from one pixel to the next in a row
};

struct ExrFrame {
  int width = 0, height = 0;
  std::vector<ExrChannel> channels;  // sorted by name in the file, as OpenEXR keeps them
  std::vector<std::pair<std::string, std::string>> strings;
  std::vector<std::pair<std::string, float>> floats;
  std::optional<glm::mat4> world_to_camera, world_to_ndc;  // standard attributes
};

// Throws std::runtime_error (OpenEXR's message) when the library refuses.
std::vector<std::uint8_t> encode_exr(const ExrFrame& frame, ExrCompression compression);

}  // namespace papilio::io
