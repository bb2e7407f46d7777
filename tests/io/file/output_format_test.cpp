#include "io/file/output_format.h"

#include <gtest/gtest.h>

#include <string>

#include "support/input_error_of.h"

namespace papilio::io {
namespace {

using papilio::testing::input_error_of;

TEST(OutputFormat, TheExtensionPicksAFormatOfTheKindsACommandWrites) {
  EXPECT_EQ(output_format_for("f_####.PNG", kFrames | kVideo, "render.output"), OutputFormat::png);
  EXPECT_EQ(output_format_for("f_####.exr", kFrames | kVideo, "render.output"), OutputFormat::exr);
  EXPECT_EQ(output_format_for("c.webm", kFrames | kVideo, "render.output"), OutputFormat::webm);
  EXPECT_EQ(output_format_for("p.png", kPlot, "--plot"), OutputFormat::png);
  EXPECT_EQ(output_format_for("t.json", kTrajectory, "--out"), OutputFormat::json);
  EXPECT_EQ(output_format_named("GLTF", kAnimation), OutputFormat::gltf);
  EXPECT_FALSE(output_format_named("png", kAnimation).has_value());
  EXPECT_FALSE(output_format_named("jpg", kFrames | kVideo | kPlot).has_value());
}

TEST(OutputFormat, AnotherExtensionIsRefusedListingWhatTheCommandTakes) {
  EXPECT_EQ(
      input_error_of([] { output_format_for("f_####.jpg", kFrames | kVideo, "render.output"); }),
      "render.output 'f_####.jpg': the extension must be .png, .exr, .mp4, .webm or .mov");
  EXPECT_EQ(input_error_of([] { output_format_for("t", kTrajectory, "trajectory file"); }),
            "trajectory file 't': the extension must be .csv or .json");
  EXPECT_EQ(output_format_names(kAnimation), "glb, gltf, fbx or chan");
  EXPECT_EQ(output_format_names(kPlot, "."), ".png or .svg");
}

}  // namespace
}  // namespace papilio::io
