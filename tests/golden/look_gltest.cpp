// The look, measured (issue 10): the side view's butterfly is not a dark
// sliver. Frames 300, 600 and 900 of the default clip from the side camera
// (trail off), at 640x360: the butterfly's pixels are those the transparent
// render of the same frame covers; their mean luminance (linear Rec. 709
// from the sRGB PNG) against the whole frame's.
#include <cmath>

#include <gtest/gtest.h>

#include "golden_image.h"
#include "support/command_line.h"

namespace papilio::golden {
namespace {

double linear(std::uint8_t c) {
  const double v = c / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

double luminance(const papilio::Image& image, std::size_t pixel) {
  const std::uint8_t* p = &image.rgba[pixel * 4];
  return 0.2126 * linear(p[0]) + 0.7152 * linear(p[1]) + 0.0722 * linear(p[2]);
}

TEST(LookGLTest, SideViewButterflyIsNotDark) {
  const fs::path dir = testing::fresh_folder("golden", "look_side");
  const std::string common =
      " --quiet --camera side --size 640x360 --set camera.trail=false --frames 300,600,900";
  ASSERT_EQ(testing::run_papilio("render" + common + " --output " + (dir / "o_####.png").string())
                .exit_code,
            0);
  ASSERT_EQ(testing::run_papilio("render" + common + " --transparent --output " +
                                 (dir / "t_####.png").string())
                .exit_code,
            0);
  for (const char* frame : {"0300", "0600", "0900"}) {
    const papilio::Image opaque = read_png(dir / ("o_" + std::string(frame) + ".png"));
    const papilio::Image mask = read_png(dir / ("t_" + std::string(frame) + ".png"));
    ASSERT_EQ(opaque.rgba.size(), mask.rgba.size());
    double all = 0, body = 0;
    std::size_t n_body = 0;
    const std::size_t pixels = opaque.rgba.size() / 4;
    for (std::size_t i = 0; i < pixels; ++i) {
      const double y = luminance(opaque, i);
      all += y;
      if (mask.rgba[i * 4 + 3] > 128) {
        body += y;
        ++n_body;
      }
    }
    ASSERT_GT(n_body, 200u) << frame;  // the butterfly is in the frame, and not a sliver
    const double ratio = (body / n_body) / (all / pixels);
    std::cout << "side frame " << frame << ": butterfly " << n_body << " px, luminance ratio "
              << ratio << "\n";
    EXPECT_GE(ratio, 0.7) << frame;
  }
}

}  // namespace
}  // namespace papilio::golden
