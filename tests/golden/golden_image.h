#pragma once
// Golden-image support (DESIGN.md "Golden-image tests"): decode PNGs, compare
// exactly first and then within a stated tolerance, write the actual and an
// amplified diff image into the build folder on failure, and regenerate the
// goldens on purpose when PAPILIO_UPDATE_GOLDENS=1.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include "base/image.h"
#include "io/image/png_encoder.h"

namespace papilio::golden {

namespace fs = std::filesystem;

// Where the committed goldens live, and where failures are written.
inline fs::path golden_dir() { return fs::path(PAPILIO_SOURCE_DIR) / "tests" / "golden"; }
inline fs::path failure_dir() { return fs::path(PAPILIO_BINARY_DIR) / "golden_failures"; }
// Scratch space for renders made by the tests (inside the build folder).
inline fs::path work_dir(const std::string& what) {
  const fs::path d = fs::path(PAPILIO_BINARY_DIR) / "golden_work" / what;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// PAPILIO_UPDATE_GOLDENS=1 (or any value other than "" / "0") rewrites the
// goldens and GOLDEN_INFO.txt instead of comparing.
inline bool update_goldens() {
  const char* v = std::getenv("PAPILIO_UPDATE_GOLDENS");
  return v && *v && std::string(v) != "0";
}

inline std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes_atomically(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  const fs::path tmp = path.string() + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

// Decodes a PNG to 8-bit RGBA (RGB files get alpha 255). Defined in golden_image.cpp.
papilio::Image decode_png(const std::vector<std::uint8_t>& encoded, const std::string& what);
inline papilio::Image read_png(const fs::path& path) {
  return decode_png(read_bytes(path), path.string());
}

// The stated tolerance for a golden that is not byte-identical:
//   * no channel of any pixel may differ by more than 8 (of 255), and
//   * at most 0.5 % of the pixels may have a channel differing by more than 2.
// Rationale: llvmpipe on another CPU / Mesa build may round a few edge samples
// or shadow-map texels differently (a few LSB, rarely more on MSAA edges);
// a real change in geometry, colour or camera moves far more pixels by far more.
struct Tolerance {
  int max_channel_diff = 8;
  int pixel_threshold = 2;  // a pixel "differs" when some channel is off by more
  double max_differing_fraction = 0.005;
};

struct Comparison {
  bool same_size = false;
  int max_channel_diff = 0;           // over every channel (alpha included) of every pixel
  std::int64_t differing_pixels = 0;  // pixels with a channel off by more than the threshold
  std::int64_t pixels = 0;
  double differing_fraction() const {
    return pixels ? double(differing_pixels) / double(pixels) : 0.0;
  }
  bool within(const Tolerance& t) const {
    return same_size && max_channel_diff <= t.max_channel_diff &&
           differing_fraction() <= t.max_differing_fraction;
  }
  std::string describe(const Tolerance& t) const {
    std::ostringstream s;
    if (!same_size) return "image sizes differ";
    s << "largest channel difference " << max_channel_diff << " (allowed " << t.max_channel_diff
      << "); pixels differing by more than " << t.pixel_threshold << ": " << differing_pixels
      << " of " << pixels << " = " << 100.0 * differing_fraction() << " % (allowed "
      << 100.0 * t.max_differing_fraction << " %)";
    return s.str();
  }
};

inline Comparison compare_images(const papilio::Image& expected, const papilio::Image& actual,
                                 const Tolerance& t) {
  Comparison c;
  c.same_size = expected.width == actual.width && expected.height == actual.height &&
                expected.rgba.size() == actual.rgba.size();
  if (!c.same_size) return c;
  c.pixels = std::int64_t(expected.width) * expected.height;
  for (std::size_t p = 0; p < expected.rgba.size(); p += 4) {
    int pixel_max = 0;
    for (int ch = 0; ch < 4; ++ch)
      pixel_max =
          std::max(pixel_max, std::abs(int(expected.rgba[p + ch]) - int(actual.rgba[p + ch])));
    c.max_channel_diff = std::max(c.max_channel_diff, pixel_max);
    if (pixel_max > t.pixel_threshold) ++c.differing_pixels;
  }
  return c;
}

// |expected - actual| per channel, amplified 16x, on black; opaque. Pixels
// that differ in alpha only show in all three colour channels.
inline papilio::Image diff_image(const papilio::Image& expected, const papilio::Image& actual) {
  papilio::Image d;
  d.width = actual.width;
  d.height = actual.height;
  d.rgba.assign(actual.rgba.size(), 0);
  if (expected.rgba.size() != actual.rgba.size()) return d;
  for (std::size_t p = 0; p < actual.rgba.size(); p += 4) {
    const int da = std::abs(int(expected.rgba[p + 3]) - int(actual.rgba[p + 3]));
    for (int ch = 0; ch < 3; ++ch) {
      const int dc = std::max(std::abs(int(expected.rgba[p + ch]) - int(actual.rgba[p + ch])), da);
      d.rgba[p + ch] = static_cast<std::uint8_t>(std::min(255, dc * 16));
    }
    d.rgba[p + 3] = 255;
  }
  return d;
}

}  // namespace papilio::golden
