#include "io/model/model_formats.h"

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io {
namespace {

using papilio::testing::input_error_of;

TEST(ModelFormats, AnExtensionOnTheListPassesInAnyCase) {
  EXPECT_EQ(input_error_of([] { check_model_extension("a/b.GLB", "guide file", kDccExtensions); }),
            "no InputError");
  EXPECT_EQ(input_error_of([] { check_model_extension("b.Dae", "model file", kModelExtensions); }),
            "no InputError");
}

TEST(ModelFormats, AnotherExtensionIsRefusedNamingTheFileAndTheAllowedOnes) {
  EXPECT_EQ(input_error_of([] { check_model_extension("shot.ase", "guide file", kDccExtensions); }),
            "guide file shot.ase is a '.ase' file; a guide file is .glb, .gltf or .fbx");
  EXPECT_EQ(input_error_of([] { check_model_extension("rig", "model file", kModelExtensions); }),
            "model file rig has no extension; a model file is .glb, .gltf, .fbx, .dae, .obj, .ply "
            "or .stl");
  EXPECT_EQ(
      input_error_of([] { check_model_extension("c.dae", "camera file", kCameraExtensions); }),
      "camera file c.dae is a '.dae' file; a camera file is .glb or .gltf");
}

}  // namespace
}  // namespace papilio::io
