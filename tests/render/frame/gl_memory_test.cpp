// The start-up estimate of GL memory (render/frame/gl_memory.h): what each EXR
// target adds, and the sizes it lets through or refuses.
#include "render/frame/gl_memory.h"

#include <gtest/gtest.h>

namespace papilio::render {
namespace {

TEST(GlMemory, EachTargetAddsItsBytesPerSampleAndPixel) {
  const double pixels = 1280.0 * 720.0;
  const double png = gl_buffer_bytes({1280, 720, 4, false, 0});
  const double exr = gl_buffer_bytes({1280, 720, 4, true, 0});
  const double depth = gl_buffer_bytes({1280, 720, 4, true, 1});
  const double all = gl_buffer_bytes({1280, 720, 4, true, 4});
  EXPECT_DOUBLE_EQ(png, pixels * (4 * 12 + 4));         // and the output's depth
  EXPECT_DOUBLE_EQ(exr - png, pixels * (4 * 4 + 8));    // half-float layer and output
  EXPECT_DOUBLE_EQ(depth - exr, pixels * (20 + 80));    // one sample's words + depth, 5 targets
  EXPECT_DOUBLE_EQ(all - exr, pixels * (4 * 20 + 80));  // the mattes at every sample
  // No multisampling counts one sample.
  EXPECT_DOUBLE_EQ(gl_buffer_bytes({1280, 720, 0, false, 0}),
                   gl_buffer_bytes({1280, 720, 1, false, 0}));
}

TEST(GlMemory, AnExrTooLargeForThePngLimitIsCaught) {
  // 8192x8192 at 4x: 3.25 GiB as PNG, passes; as EXR with every pass, 14.5 GiB.
  EXPECT_LT(gl_buffer_bytes({8192, 8192, 4, false, 0}), kMaxGlBufferBytes);
  EXPECT_GT(gl_buffer_bytes({8192, 8192, 4, true, 0}), kMaxGlBufferBytes);
  EXPECT_GT(gl_buffer_bytes({8192, 8192, 4, true, 4}), kMaxGlBufferBytes);
  // Depth alone at 8x costs the data passes one sample, not eight.
  EXPECT_LT(gl_buffer_bytes({4096, 4096, 8, true, 1}), gl_buffer_bytes({4096, 4096, 8, true, 8}));
  // The largest side at 8x: no overflow on the way to the refusal.
  EXPECT_GT(gl_buffer_bytes({16384, 16384, 8, true, 8}), 1e11);
}

}  // namespace
}  // namespace papilio::render
