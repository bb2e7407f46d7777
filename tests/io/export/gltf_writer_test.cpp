#include "io/export/gltf_writer.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.h"
#include "io/model/model_import.h"
#include "support/model_test_util.h"

namespace papilio::io {
namespace {

scene::Mesh quad(const std::string& name, int material) {
  scene::Mesh mesh;
  mesh.name = name;
  mesh.material = material;
  mesh.vertices = {{{0, 0, 0}, {0, 1, 0}, {0, 0}},
                   {{0.01f, 0, 0}, {0, 1, 0}, {1, 0}},
                   {{0.01f, 0, -0.01f}, {0, 1, 0}, {1, 1}},
                   {{0, 0, -0.01f}, {0, 1, 0}, {0, 1}}};
  mesh.indices = {0, 2, 1, 0, 3, 2};
  return mesh;
}

// Small offsets on purpose: assimp 5.2's exporter would drop transforms within 1e-2 of identity.
scene::Model sample_model() {
  scene::Model model;
  papilio::Image texture;
  texture.width = 4;
  texture.height = 2;
  for (int i = 0; i < 8; ++i)
    texture.rgba.insert(texture.rgba.end(),
                        {std::uint8_t(30 * i), 200, 10, std::uint8_t(i < 4 ? 0 : 255)});
  model.textures.push_back(texture);
  model.materials.push_back({.name = "wing",
                             .base_color = {1, 1, 1, 1},
                             .texture = 0,
                             .double_sided = true,
                             .alpha_cutoff = 0.3f});
  model.materials.push_back({.name = "body", .base_color = {0.1f, 0.2f, 0.3f, 1.0f}});
  model.meshes = {quad("a", 0), quad("b", 1)};
  model.nodes.push_back({.name = "root", .meshes = {}});
  model.nodes.push_back(
      {.name = "body",
       .parent = 0,
       .local_transform = glm::translate(glm::mat4(1), glm::vec3(0.001f, -0.002f, 0.0005f)),
       .meshes = {1}});
  model.nodes.push_back(
      {.name = "wing_left",
       .parent = 1,
       .local_transform = glm::rotate(glm::translate(glm::mat4(1), glm::vec3(0.0021f, 0.001f, 0)),
                                      0.3f, glm::vec3(0, 0, 1)),
       .meshes = {0}});
  model.nodes.push_back({.name = "far",
                         .parent = 0,
                         .local_transform = glm::scale(
                             glm::translate(glm::mat4(1), glm::vec3(5, 6, 7)), glm::vec3(2)),
                         .meshes = {}});
  return model;
}

void expect_round_trip(GltfFormat format, const std::string& file_name) {
  const auto dir = test::scratch_dir("gltf");
  const auto path = dir / file_name;
  const scene::Model written = sample_model();
  write_gltf(written, path, format);
  const scene::Model read = load_model(path);
  ASSERT_EQ(read.nodes.size(), written.nodes.size());
  for (std::size_t i = 0; i < written.nodes.size(); ++i) {
    EXPECT_EQ(read.nodes[i].name, written.nodes[i].name);
    EXPECT_EQ(read.nodes[i].parent, written.nodes[i].parent);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        EXPECT_NEAR(read.nodes[i].local_transform[c][r], written.nodes[i].local_transform[c][r],
                    1e-6)
            << written.nodes[i].name << " [" << c << "][" << r << "]";
      }
    }
    ASSERT_EQ(read.nodes[i].meshes.size(), written.nodes[i].meshes.size()) << written.nodes[i].name;
    for (std::size_t m = 0; m < written.nodes[i].meshes.size(); ++m) {
      const scene::Mesh& a = written.meshes[written.nodes[i].meshes[m]];
      const scene::Mesh& b = read.meshes[read.nodes[i].meshes[m]];
      EXPECT_EQ(b.vertices.size(), a.vertices.size());
      EXPECT_EQ(b.indices.size(), a.indices.size());
      // The importer may reorder vertices (JoinIdenticalVertices): match each one by position.
      for (const scene::Vertex& va : a.vertices) {
        const auto match =
            std::find_if(b.vertices.begin(), b.vertices.end(), [&](const scene::Vertex& vb) {
              return glm::distance(va.position, vb.position) < 1e-7f;
            });
        ASSERT_NE(match, b.vertices.end());
        EXPECT_NEAR(glm::distance(va.uv, match->uv), 0.0f, 1e-6f);
        EXPECT_NEAR(glm::distance(va.normal, match->normal), 0.0f, 1e-6f);
      }
      const scene::Material& ma = written.materials[a.material];
      const scene::Material& mb = read.materials[b.material];
      EXPECT_EQ(mb.name, ma.name);
      EXPECT_EQ(mb.double_sided, ma.double_sided);
      EXPECT_FLOAT_EQ(mb.alpha_cutoff, ma.alpha_cutoff);
      EXPECT_NEAR(glm::distance(mb.base_color, ma.base_color), 0.0f, 1e-6f);
      ASSERT_EQ(mb.texture >= 0, ma.texture >= 0);
      if (ma.texture >= 0) {
        EXPECT_EQ(read.textures[mb.texture].width, written.textures[ma.texture].width);
        EXPECT_EQ(read.textures[mb.texture].rgba, written.textures[ma.texture].rgba);
      }
    }
  }
  // Only the result is left: no staging folder.
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, format == GltfFormat::glb ? 1 : 2);
}

TEST(GltfWriter, GlbRoundTripsThroughLoadModel) { expect_round_trip(GltfFormat::glb, "model.glb"); }

TEST(GltfWriter, GltfWithBinRoundTripsThroughLoadModel) {
  expect_round_trip(GltfFormat::gltf, "model.gltf");
  // The buffer is referenced by a bare name, not a temporary path.
  const auto dir = test::scratch_dir("gltf");
  write_gltf(sample_model(), dir / "m.gltf", GltfFormat::gltf);
  std::ifstream in(dir / "m.gltf");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"m.bin\""), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(dir / "m.bin"));
}

TEST(GltfWriter, FormatFollowsTheExtension) {
  EXPECT_EQ(gltf_format_for_path("a/b.glb"), GltfFormat::glb);
  EXPECT_EQ(gltf_format_for_path("b.GLTF"), GltfFormat::gltf);
  EXPECT_THROW(gltf_format_for_path("b.fbx"), InputError);
}

TEST(GltfWriter, MissingOutputFolderIsAnInputError) {
  const auto path = test::scratch_dir("gltf") / "no" / "such" / "x.glb";
  EXPECT_THROW(write_gltf(sample_model(), path, GltfFormat::glb), InputError);
}

TEST(GltfWriter, OverwritesAnExistingFile) {
  const auto path = test::scratch_dir("gltf") / "x.glb";
  std::ofstream(path) << "old";
  write_gltf(sample_model(), path, GltfFormat::glb);
  EXPECT_EQ(load_model(path).nodes.size(), sample_model().nodes.size());
}

}  // namespace
}  // namespace papilio::io
