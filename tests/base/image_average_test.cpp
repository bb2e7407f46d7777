// Motion blur's average of sub-frames.
#include "base/image_average.h"

#include <cmath>

#include <gtest/gtest.h>

namespace papilio {
namespace {

TEST(ImageAverage, AveragesInLinearLightWithPremultipliedAlpha) {
  Image black{1, 1, {0, 0, 0, 255}}, white{1, 1, {255, 255, 255, 255}}, clear{1, 1, {0, 0, 0, 0}};
  const Image grey = average_images({black, white});
  EXPECT_EQ(grey.rgba[0], 188);  // linear 0.5 is sRGB 188, not 128
  const Image half = average_images({white, clear});
  EXPECT_EQ(half.rgba[0], 255);  // straight alpha keeps the colour
  EXPECT_EQ(half.rgba[3], 128);
}

}  // namespace
}  // namespace papilio
