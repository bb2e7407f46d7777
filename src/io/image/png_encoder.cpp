#include "io/image/png_encoder.h"

#include <libdeflate.h>

#include <array>
#include <climits>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Chosen by a scratch benchmark on a 1280x720 RGB synthetic render (sky
// gradient with a sun glow over a perspective checkered, textured ground, 4x
// supersampled edges); one core, CPU time, best of 5, on a machine busy with
// parallel builds (so absolute times are pessimistic). ms / KB:
//   filter \ deflate    stb's own q8   libdeflate 1   4        6        9
//   sub (chosen)         70 / 466       12 / 343      20 / 307  37 / 290  303 / 248
//   none                 59 / 487       10 / 404      18 / 306  29 / 283   86 / 278
//   up                   79 / 612       13 / 442      24 / 407  42 / 389  294 / 362
//   paeth                90 / 555       19 / 403      32 / 370  52 / 352  347 / 316
//   adaptive (stb's)     99 / 536       32 / 388      52 / 355  66 / 337  353 / 300
// encode_png as shipped (sub, level 4, per-thread buffers): 17 ms / 307 KB RGB,
// 19 ms / 362 KB RGBA. With +-0.5 LSB dither noise (the worst case): stb's
// defaults 160 ms / 983 KB, shipped 26 ms / 553 KB (none: 573 KB). Only flat
// rows of a pure vertical gradient favour "none" (45 vs 54 KB, both ~6 ms);
// "sub" wins or ties once there is texture or noise, so it is the robust fixed
// choice, and fixing a filter skips stb's try-all-five pass (~3x the time).
constexpr int kPngFilterSub = 1;
struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

// The level of the encode running on this thread. stb passes its own global
// level to the zlib hook, which cannot differ between threads; this can.
thread_local int t_deflate_level = papilio::io::kFrameDeflateLevel;

// A libdeflate compressor must not be shared between threads; one per thread
// and level avoids re-allocating its tables for every frame.
libdeflate_compressor* thread_compressor(int level) {
  thread_local std::array<std::unique_ptr<libdeflate_compressor, CompressorDeleter>, 13>
      compressors;
  auto& compressor = compressors[static_cast<std::size_t>(level)];
  if (!compressor) compressor.reset(libdeflate_alloc_compressor(level));
  return compressor.get();
}

// stb's allocations (the filtered rows, the zlib stream, the PNG) are a few
// MB per 720p frame. Fresh allocations that size come from mmap and are
// page-faulted in on every frame, which measured 6 ms of the ~30 ms encode;
// each thread keeps its last few large blocks instead. Everything stb
// allocates in a call is freed in that call on the same thread.
constexpr std::size_t kCachedBlockMinBytes = std::size_t{256} << 10;
constexpr std::size_t kCachedBlocksPerThread = 4;
constexpr std::size_t kHeaderBytes = alignof(std::max_align_t);  // holds the capacity

class BlockCache {
 public:
  BlockCache() = default;
  BlockCache(const BlockCache&) = delete;
  BlockCache& operator=(const BlockCache&) = delete;
  ~BlockCache() {
    for (void* block : blocks_) std::free(block);
  }
  // The smallest cached block of at least `bytes`, or null.
  void* take(std::size_t bytes) {
    auto best = blocks_.end();
    for (auto it = blocks_.begin(); it != blocks_.end(); ++it) {
      if (capacity(*it) >= bytes && (best == blocks_.end() || capacity(*it) < capacity(*best)))
        best = it;
    }
    if (best == blocks_.end()) return nullptr;
    void* block = *best;
    blocks_.erase(best);
    return block;
  }
  // False when the block should go back to the system.
  bool keep(void* block) {
    if (capacity(block) < kCachedBlockMinBytes) return false;
    if (blocks_.size() == kCachedBlocksPerThread) {  // drop the smallest
      auto smallest = blocks_.begin();
      for (auto it = blocks_.begin(); it != blocks_.end(); ++it) {
        if (capacity(*it) < capacity(*smallest)) smallest = it;
      }
      if (capacity(*smallest) >= capacity(block)) return false;
      std::free(*smallest);
      blocks_.erase(smallest);
    }
    blocks_.push_back(block);
    return true;
  }
  static std::size_t capacity(void* block) {
    std::size_t bytes = 0;
    std::memcpy(&bytes, block, sizeof bytes);
    return bytes;
  }

 private:
  std::vector<void*> blocks_;  // each starts with a header holding its capacity
};

thread_local BlockCache block_cache;

void* cached_malloc(std::size_t bytes) {
  void* block = block_cache.take(bytes);
  if (block == nullptr) {
    block = std::malloc(kHeaderBytes + bytes);
    if (block == nullptr) return nullptr;
    std::memcpy(block, &bytes, sizeof bytes);
  }
  return static_cast<unsigned char*>(block) + kHeaderBytes;
}

void cached_free(void* memory) {
  if (memory == nullptr) return;
  void* block = static_cast<unsigned char*>(memory) - kHeaderBytes;
  if (!block_cache.keep(block)) std::free(block);
}

// Required by stb alongside STBIW_MALLOC; the PNG path does not call it today.
[[maybe_unused]] void* cached_realloc(void* memory, std::size_t bytes) {
  if (memory == nullptr) return cached_malloc(bytes);
  const std::size_t old_bytes =
      BlockCache::capacity(static_cast<unsigned char*>(memory) - kHeaderBytes);
  if (old_bytes >= bytes) return memory;
  void* grown = cached_malloc(bytes);
  if (grown == nullptr) return nullptr;
  std::memcpy(grown, memory, old_bytes);
  cached_free(memory);
  return grown;
}

// stb's STBIW_ZLIB_COMPRESS hook. stb releases the result with STBIW_FREE,
// so the buffer comes from the matching STBIW_MALLOC. Returns null on
// failure, which makes stb fail the whole write.
unsigned char* libdeflate_zlib(unsigned char* data, int data_len, int* out_len,
                               int /*stb_quality: t_deflate_level instead*/) {
  libdeflate_compressor* compressor = thread_compressor(t_deflate_level);
  if (compressor == nullptr || data_len < 0) return nullptr;
  const auto in_bytes = static_cast<std::size_t>(data_len);
  const std::size_t bound = libdeflate_zlib_compress_bound(compressor, in_bytes);
  auto* out = static_cast<unsigned char*>(cached_malloc(bound));
  if (out == nullptr) return nullptr;
  const std::size_t written = libdeflate_zlib_compress(compressor, data, in_bytes, out, bound);
  if (written == 0) {
    cached_free(out);
    return nullptr;
  }
  *out_len = static_cast<int>(written);
  return out;
}

}  // namespace

#define STBIW_ZLIB_COMPRESS libdeflate_zlib
#define STBIW_MALLOC(bytes) cached_malloc(bytes)
#define STBIW_REALLOC(memory, bytes) cached_realloc(memory, bytes)
#define STBIW_FREE(memory) cached_free(memory)
#define STB_IMAGE_WRITE_IMPLEMENTATION
// Static: the one copy of stb_image_write in papilio, private to this file
// (a test may compile its own as a baseline).
#define STB_IMAGE_WRITE_STATIC
#define STBI_WRITE_NO_STDIO
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wpedantic"
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop

namespace papilio::io {

namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

// stb's settings are process-wide globals: set them once, before the first
// encode (magic statics make this thread safe), and never again.
void configure_stb_once() {
  static const bool configured = [] {
    stbi_write_force_png_filter = kPngFilterSub;
    stbi_flip_vertically_on_write(0);
    return true;
  }();
  (void)configured;
}

}  // namespace

namespace {

void check_encodable(const Image& image) {
  if (image.width <= 0 || image.height <= 0) {
    throw std::runtime_error("encode_png: empty image " + std::to_string(image.width) + "x" +
                             std::to_string(image.height));
  }
  const auto pixels =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.rgba.size() != pixels * 4) {
    throw std::runtime_error("encode_png: image " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " holds " +
                             std::to_string(image.rgba.size()) + " bytes, expected " +
                             std::to_string(pixels * 4));
  }
  // stb indexes the filtered rows with int.
  if (pixels * 4 + static_cast<std::size_t>(image.height) > static_cast<std::size_t>(INT_MAX)) {
    throw std::runtime_error("encode_png: image " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " is too large for the PNG encoder");
  }
}

// Drops alpha: RGBA pixels from `rgba` packed as RGB into `rgb` (which may be
// the same buffer: each write lands at or before the bytes it reads).
void pack_rgb(const std::uint8_t* rgba, std::uint8_t* rgb, std::size_t pixels) {
  for (std::size_t i = 0; i < pixels; ++i) {
    rgb[i * 3 + 0] = rgba[i * 4 + 0];
    rgb[i * 3 + 1] = rgba[i * 4 + 1];
    rgb[i * 3 + 2] = rgba[i * 4 + 2];
  }
}

std::vector<std::uint8_t> encode_pixels(const std::uint8_t* data, int width, int height,
                                        int channels, int deflate_level) {
  if (deflate_level < 1 || deflate_level > 12) {
    throw std::invalid_argument("encode_png: deflate level " + std::to_string(deflate_level) +
                                " is outside libdeflate's 1..12");
  }
  configure_stb_once();
  t_deflate_level = deflate_level;
  std::vector<std::uint8_t> png;
  if (stbi_write_png_to_func(append_bytes, &png, width, height, channels, data, width * channels) ==
      0) {
    throw std::runtime_error("encode_png: PNG encoding failed for a " + std::to_string(width) +
                             "x" + std::to_string(height) + " image (out of memory?)");
  }
  return png;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, bool with_alpha, int deflate_level) {
  check_encodable(image);
  if (with_alpha)
    return encode_pixels(image.rgba.data(), image.width, image.height, 4, deflate_level);
  const auto pixels =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  // Kept per thread for the same page-fault reason as the block cache.
  thread_local std::vector<std::uint8_t> rgb;
  rgb.resize(pixels * 3);
  pack_rgb(image.rgba.data(), rgb.data(), pixels);
  return encode_pixels(rgb.data(), image.width, image.height, 3, deflate_level);
}

std::vector<std::uint8_t> encode_png(Image&& image, bool with_alpha, int deflate_level) {
  check_encodable(image);
  if (with_alpha)
    return encode_pixels(image.rgba.data(), image.width, image.height, 4, deflate_level);
  const auto pixels =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  pack_rgb(image.rgba.data(), image.rgba.data(), pixels);
  return encode_pixels(image.rgba.data(), image.width, image.height, 3, deflate_level);
}

}  // namespace papilio::io
