// Blender's EXR reader on papilio's multi-layer frames: its compositor's Image
// node finds every pass, and the beauty, depth and Vector it passes on (written back
// out by its Composite node as float EXR) are papilio's. Blender 3.4's
// compositor carries 1-, 3- and 4-channel passes only: the two-channel
// motion.u/v (Nuke's layout) is listed but arrives as its "missing" magenta,
// as any two-channel pass does; the four-channel Vector (Blender's layout)
// arrives whole, as Vector Blur's Speed input takes it. Skipped with a visible
// notice where `blender` is not on PATH.
#include <cmath>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

#include "export/blender_test_support.h"
#include "support/command_line.h"
#include "support/read_exr.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

using BlenderExr = BlenderTest;

TEST_F(BlenderExr, TheCompositorReadsEveryPassWithPapiliosValues) {
  const fs::path dir = scratch_folder("exr");
  ASSERT_EQ(
      run_papilio("render --quiet --size 160x90 --frames 300 --set "
                  "\"render.passes=['beauty','depth','motion','vector','cryptomatte']\" --output " +
                  (dir / "f_####.exr").string())
          .exit_code,
      0);
  const CommandResult r =
      run_blender_script("blender_read_exr.py", (dir / "f_0300.exr").string() + " 160 90 " +
                                                    dir.string() + " Combined Depth Vector");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* socket : {"\"Combined\"", "\"Alpha\"", "\"Depth\"", "\"motion\"", "\"Vector\"",
                             "\"CryptoObject00\"", "\"CryptoObject01\"", "\"CryptoObject02\""})
    EXPECT_NE(r.out.find(socket), std::string::npos) << socket << " missing from " << r.out;

  const ExrContents ours = read_exr(dir / "f_0300.exr");
  const ExrContents combined = read_exr(dir / "Combined.exr");
  const ExrContents depth = read_exr(dir / "Depth.exr");
  const ExrContents vector = read_exr(dir / "Vector.exr");
  ASSERT_EQ(depth.width, 160);
  ASSERT_EQ(depth.height, 90);
  double worst_rgb = 0, worst_z = 0, worst_vector[4] = {0, 0, 0, 0},
         largest_vector[4] = {0, 0, 0, 0};
  const char* vector_in[4] = {"Vector.X", "Vector.Y", "Vector.Z", "Vector.W"};
  const char* vector_out[4] = {"R", "G", "B", "A"};
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 160; ++x) {
      for (const char* c : {"R", "G", "B", "A"})
        worst_rgb = std::max(
            worst_rgb, static_cast<double>(std::abs(combined.at(c, x, y) - ours.at(c, x, y))));
      const double z = ours.at("Z", x, y);
      if (z < 1e9) worst_z = std::max(worst_z, std::abs(depth.at("R", x, y) - z) / z);
      for (int c = 0; c < 4; ++c) {
        largest_vector[c] =
            std::max(largest_vector[c], static_cast<double>(std::abs(ours.at(vector_in[c], x, y))));
        worst_vector[c] =
            std::max(worst_vector[c], static_cast<double>(std::abs(vector.at(vector_out[c], x, y) -
                                                                   ours.at(vector_in[c], x, y))));
      }
    }
  std::cout << "Blender against papilio: beauty " << worst_rgb << ", Z (relative) " << worst_z
            << ", Vector " << worst_vector[0] << " " << worst_vector[1] << " " << worst_vector[2]
            << " " << worst_vector[3] << " px\n";
  EXPECT_LT(worst_rgb, 1e-3);  // half in, float out
  EXPECT_LT(worst_z, 1e-6);
  // Blender's Vector socket carries all four of ours (they move: the camera follows).
  for (int c = 0; c < 4; ++c) {
    EXPECT_LT(worst_vector[c], 1e-3) << vector_in[c];
    EXPECT_GT(largest_vector[c], 0.5) << vector_in[c] << " is still";
  }
}

}  // namespace
}  // namespace papilio::testing
