#include "io/model/model_import.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "support/input_error_of.h"
#include "support/model_test_util.h"

namespace papilio::io {
namespace {

using papilio::testing::input_error_of;

int node_index(const scene::Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

TEST(ModelImport, ButterflyAssetHasBodyAndWingNodes) {
  const scene::Model model = load_model(test::butterfly_asset());
  const int root = node_index(model, "butterfly");
  const int body = node_index(model, "body");
  const int left = node_index(model, "wing_left");
  const int right = node_index(model, "wing_right");
  ASSERT_GE(root, 0);
  ASSERT_GE(body, 0);
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_EQ(model.nodes[root].parent, -1);
  EXPECT_EQ(model.nodes[body].parent, root);
  EXPECT_EQ(model.nodes[left].parent, body);
  EXPECT_EQ(model.nodes[right].parent, body);
  for (const char* part : {"thorax", "head", "abdomen", "antenna_left", "antenna_right"}) {
    const int i = node_index(model, part);
    ASSERT_GE(i, 0) << part;
    EXPECT_EQ(model.nodes[i].parent, body) << part;
    EXPECT_FALSE(model.nodes[i].meshes.empty()) << part;
  }
  // Hinges sit on the body's sides, mirrored: left at +X.
  const glm::vec3 left_hinge(model.nodes[left].local_transform[3]);
  const glm::vec3 right_hinge(model.nodes[right].local_transform[3]);
  EXPECT_GT(left_hinge.x, 0.001f);
  EXPECT_FLOAT_EQ(right_hinge.x, -left_hinge.x);
  EXPECT_FLOAT_EQ(right_hinge.y, left_hinge.y);
  EXPECT_FLOAT_EQ(right_hinge.z, left_hinge.z);
}

// Span in the wing node's frame: hinge at the origin, tip at +-L along X.
float max_abs_x(const scene::Model& model, int node, float* min_x, float* max_x) {
  *min_x = 1e9f;
  *max_x = -1e9f;
  for (const int m : model.nodes[node].meshes) {
    for (const scene::Vertex& v : model.meshes[m].vertices) {
      *min_x = std::min(*min_x, v.position.x);
      *max_x = std::max(*max_x, v.position.x);
    }
  }
  return std::max(std::abs(*min_x), std::abs(*max_x));
}

TEST(ModelImport, WingsSpanTheWingLengthOutwardFromTheHinge) {
  const scene::Model model = load_model(test::butterfly_asset());
  float min_x = 0, max_x = 0;
  EXPECT_NEAR(max_abs_x(model, node_index(model, "wing_left"), &min_x, &max_x), 0.055, 1e-4);
  EXPECT_GE(min_x, -1e-6f);  // left wing lies entirely on +X
  EXPECT_NEAR(max_abs_x(model, node_index(model, "wing_right"), &min_x, &max_x), 0.055, 1e-4);
  EXPECT_LE(max_x, 1e-6f);
  // Flat, in the node's XZ plane, facing up.
  for (const int m : model.nodes[node_index(model, "wing_left")].meshes) {
    for (const scene::Vertex& v : model.meshes[m].vertices) {
      EXPECT_NEAR(v.position.y, 0.0f, 1e-7f);
      EXPECT_GT(v.normal.y, 0.99f);
    }
  }
}

TEST(ModelImport, WingMaterialIsDoubleSidedAlphaCutAndTextured) {
  const scene::Model model = load_model(test::butterfly_asset());
  const int left = node_index(model, "wing_left");
  ASSERT_FALSE(model.nodes[left].meshes.empty());
  const scene::Mesh& mesh = model.meshes[model.nodes[left].meshes.front()];
  ASSERT_GE(mesh.material, 0);
  const scene::Material& material = model.materials[mesh.material];
  EXPECT_TRUE(material.double_sided);
  EXPECT_FLOAT_EQ(material.alpha_cutoff, 0.5f);
  ASSERT_GE(material.texture, 0);
  const papilio::Image& texture = model.textures[material.texture];
  ASSERT_GT(texture.width, 0);
  ASSERT_EQ(texture.rgba.size(), std::size_t(texture.width) * texture.height * 4);
  int transparent = 0, opaque = 0;
  for (std::size_t i = 3; i < texture.rgba.size(); i += 4) {
    transparent += texture.rgba[i] == 0;
    opaque += texture.rgba[i] == 255;
  }
  EXPECT_GT(transparent, texture.width * texture.height / 10);
  EXPECT_GT(opaque, texture.width * texture.height / 10);
  for (const scene::Vertex& v : mesh.vertices) {  // UVs stay on the texture
    EXPECT_GE(v.uv.x, 0.0f);
    EXPECT_LE(v.uv.x, 1.0f);
    EXPECT_GE(v.uv.y, 0.0f);
    EXPECT_LE(v.uv.y, 1.0f);
  }
}

TEST(ModelImport, MissingFileIsAnInputErrorNamingThePath) {
  const auto path = test::scratch_dir("import") / "nope.glb";
  try {
    load_model(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(ModelImport, UnreadableFileIsAnInputErrorNamingThePath) {
  const auto path = test::scratch_dir("import") / "x.fbx";
  std::ofstream(path) << "this is not a model\n";
  try {
    load_model(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("assimp"), std::string::npos) << e.what();
  }
}

std::filesystem::path fuzz_finding(const std::string& name) {
  return std::filesystem::path(PAPILIO_SOURCE_DIR) / "tests/fuzz/corpus/model_import" / name;
}

TEST(ModelImport, AGlbWhoseHeaderClaimsMoreThanTheFileIsRefusedBeforeAssimp) {
  // The fuzzer's finding: 600 bytes claiming a 2 GB JSON chunk made assimp allocate it.
  const std::string message =
      input_error_of([] { load_model(fuzz_finding("regression_oom_glb_chunk_length.glb")); });
  EXPECT_NE(message.find("is not a valid GLB: its header claims"), std::string::npos) << message;
}

TEST(ModelImport, AFileThatIsNotWhatItsExtensionSaysIsRefusedBeforeAssimpGuesses) {
  // The fuzzer's finding: 66 bytes named .glb that are no GLB; assimp then tried every importer
  // and one read past its buffer.
  const std::string not_glb =
      input_error_of([] { load_model(fuzz_finding("regression_overflow_not_a_glb.glb")); });
  EXPECT_NE(not_glb.find("is not a GLB"), std::string::npos) << not_glb;
  const auto not_json = test::scratch_dir("import") / "x.gltf";
  std::ofstream(not_json) << "glTF but not JSON";
  const std::string not_gltf = input_error_of([&] { load_model(not_json); });
  EXPECT_NE(not_gltf.find("is not a glTF"), std::string::npos) << not_gltf;
}

}  // namespace
}  // namespace papilio::io
