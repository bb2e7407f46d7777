#pragma once
// The GL buffers a renderer needs, estimated before any is made: llvmpipe
// keeps every target in the process's memory, so a size too large for it is
// refused up front (exit 2) instead of failing with a GL error mid-run.

namespace papilio::render {

struct GlBufferNeeds {
  int width_px = 0, height_px = 0;
  int msaa = 0;                // 0 or 1: one sample
  bool linear_output = false;  // the EXR beauty's half-float layer and output
  // The EXR data passes' samples a pixel (data_pass.h): 0 for none, 1 for
  // distance and motion alone, the msaa's with the Cryptomatte mattes.
  int data_pass_samples = 0;
};

// The data passes' matte resolve ranks at most this many samples a pixel
// (data_resolve.frag's kMaxSamples).
inline constexpr int kMaxMatteSamples = 8;

// Bytes, in double so a 16384x16384 request cannot overflow. Per sample:
// the model layer's colour and depth and the output's colour, counted at
// 4 bytes each (12), and 4 more for the half-float layer; per data-pass
// sample its 16-byte words and depth (20). Per pixel: the output's depth (4);
// the half-float output grows by 4 and its readback copy takes 4 more (8);
// the data passes' five resolved RGBA32F targets (80).
inline double gl_buffer_bytes(const GlBufferNeeds& n) {
  const double samples = n.msaa > 1 ? n.msaa : 1;
  const bool data = n.data_pass_samples > 0;
  const double per_sample = 12.0 + (n.linear_output ? 4.0 : 0.0);
  const double per_pixel = 4.0 + (n.linear_output ? 8.0 : 0.0) + (data ? 80.0 : 0.0) +
                           20.0 * (data ? n.data_pass_samples : 0);
  return static_cast<double>(n.width_px) * n.height_px * (samples * per_sample + per_pixel);
}

constexpr double kMaxGlBufferBytes = 4.0 * (1 << 30);

}  // namespace papilio::render
