// Frames are a pure function of their input (DESIGN.md): the same draw list
// gives the same bytes on every call, in a fresh renderer, in another process,
// and (within a stated tolerance, exactly in practice) on the other backend.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "render/renderer.h"
#include "render/test_scenes.h"

namespace papilio::render {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;

papilio::Image render_full_look(GlBackend backend) {
  const auto context = create_gl_context(backend);
  const scene::Model model = testing::butterfly_like_model();
  Renderer renderer(*context, model, {kWidth, kHeight, 4});
  return renderer.render(testing::butterfly_like_frame(kWidth, kHeight));
}

// FNV-1a: enough to compare images across a pipe.
std::uint64_t fingerprint(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

TEST(DeterminismGLTest, RepeatedRendersGiveEqualBytes) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::butterfly_like_model();
  const scene::FrameDrawList frame = testing::butterfly_like_frame(kWidth, kHeight);
  Renderer renderer(*context, model, {kWidth, kHeight, 4});
  const papilio::Image first = renderer.render(frame);
  papilio::Image reused;
  renderer.render(frame, reused);
  renderer.render(frame, reused);  // into storage that already holds a frame
  EXPECT_EQ(first.rgba, reused.rgba);
  Renderer fresh(*context, model, {kWidth, kHeight, 4});
  EXPECT_EQ(first.rgba, fresh.render(frame).rgba);
}

TEST(DeterminismGLTest, AnotherProcessGivesEqualBytes) {
  // Fork before this process touches GL, so the child starts clean.
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(fds[0]);
    std::uint64_t h = 0;
    try {
      h = fingerprint(render_full_look(GlBackend::osmesa).rgba);
    } catch (...) {
      _exit(2);
    }
    const bool ok = write(fds[1], &h, sizeof h) == static_cast<ssize_t>(sizeof h);
    _exit(ok ? 0 : 3);
  }
  close(fds[1]);
  std::uint64_t child_hash = 0;
  const ssize_t got = read(fds[0], &child_hash, sizeof child_hash);
  close(fds[0]);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
  ASSERT_EQ(got, static_cast<ssize_t>(sizeof child_hash));
  EXPECT_EQ(child_hash, fingerprint(render_full_look(GlBackend::osmesa).rgba));
}

TEST(BackendParityGLTest, OsmesaAndEglGiveTheSameImage) {
  const papilio::Image osmesa = render_full_look(GlBackend::osmesa);
  const papilio::Image egl = render_full_look(GlBackend::egl);
  ASSERT_EQ(osmesa.rgba.size(), egl.rgba.size());
  int max_diff = 0;
  std::size_t differing_pixels = 0;
  for (std::size_t i = 0; i < osmesa.rgba.size(); i += 4) {
    int pixel_diff = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      pixel_diff = std::max(pixel_diff, std::abs(osmesa.rgba[i + c] - egl.rgba[i + c]));
    }
    max_diff = std::max(max_diff, pixel_diff);
    differing_pixels += pixel_diff != 0;
  }
  const double fraction = static_cast<double>(differing_pixels) / (kWidth * kHeight);
  std::cout << "osmesa vs egl: largest channel difference " << max_diff << ", differing pixels "
            << fraction * 100.0 << "%\n";
  // Both are the same llvmpipe, so we expect identical bytes; the stated
  // tolerance covers a future backend whose rasteriser differs slightly.
  EXPECT_LE(max_diff, 2);
  EXPECT_LE(fraction, 0.001);
}

}  // namespace
}  // namespace papilio::render
