#include "io/model/model_import.h"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "gltf_test_files.h"
#include "io/model/model_formats.h"
#include "io/model/model_limits.h"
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

// The corpus's seeds: a first byte below the number of formats picks the extension
// (kModelExtensions[byte]) the rest is written under, as the fuzz target does.
std::filesystem::path seed_as_file(const std::string& name) {
  std::ifstream in(fuzz_finding(name), std::ios::binary);
  std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::string extension = ".glb";
  if (!bytes.empty() && static_cast<unsigned char>(bytes[0]) < kModelExtensions.size()) {
    extension = kModelExtensions[static_cast<unsigned char>(bytes[0])];
    bytes.erase(0, 1);
  }
  const auto file = test::scratch_dir("seed_" + name) / (name + extension);
  std::ofstream(file, std::ios::binary) << bytes;
  return file;
}

TEST(ModelImport, EveryFormatTheReadersTakeImports) {
  for (const char* seed : {"seed_triangle.glb", "seed_triangle_gltf", "seed_triangle_ascii_fbx",
                           "seed_triangle_binary_fbx", "seed_triangle_dae", "seed_triangle_obj",
                           "seed_triangle_ascii_ply", "seed_triangle_binary_ply",
                           "seed_triangle_ascii_stl", "seed_triangle_binary_stl"}) {
    const auto file = seed_as_file(seed);
    const scene::Model model = load_model(file);
    ASSERT_FALSE(model.meshes.empty()) << file;
    EXPECT_EQ(model.meshes.front().indices.size(), 3u) << file;
  }
}

TEST(ModelImport, AFormatOffTheListIsRefusedNamingTheOnesTaken) {
  // A bad .ase took assimp 7 s and 1.25 GB (issue 22): only checked formats reach assimp.
  const auto file = test::scratch_dir("import") / "x.ase";
  std::ofstream(file) << "*3DSMAX_ASCIIEXPORT 200\n";
  EXPECT_EQ(input_error_of([&] { load_model(file); }),
            "model file " + file.string() +
                " is a '.ase' file; a model file is .glb, .gltf, .fbx, .dae, .obj, .ply or .stl");
}

// Issue 22 section 4: inputs that crashed (exit 139) or hung assimp through load_model.
TEST(ModelImport, ACycleOrADeepNestingIsRefusedBeforeAssimp) {
  const auto dir = test::scratch_dir("hostile");
  struct Case {
    std::filesystem::path file;
    std::string says;
  };
  std::vector<Case> cases;
  cases.push_back(
      {seed_as_file("regression_collada_self_instance"), "node 'a' is its own ancestor"});
  cases.push_back({seed_as_file("regression_fbx_model_cycle"), "is its own ancestor"});
  test::write_node_graph_gltf(dir / "chain.gltf", test::node_chain(20'000));
  cases.push_back({dir / "chain.gltf", "nodes nested more than 1000 levels deep"});
  {
    std::ofstream out(dir / "nested.dae");
    out << R"(<?xml version="1.0"?><COLLADA version="1.4.1"><library_visual_scenes>)"
        << R"(<visual_scene id="s">)";
    for (int i = 0; i < 100'000; ++i) out << "<node>";
    for (int i = 0; i < 100'000; ++i) out << "</node>";
    out << R"(</visual_scene></library_visual_scenes></COLLADA>)";
  }
  cases.push_back({dir / "nested.dae", "XML elements nested more than 1000 levels deep"});
  {
    std::ofstream out(dir / "nested.fbx");
    out << "; FBX 7.4.0 project file\n";
    for (int i = 0; i < 200'000; ++i) out << "A: {";
    for (int i = 0; i < 200'000; ++i) out << "}";
  }
  cases.push_back({dir / "nested.fbx", "FBX records nested more than 1000 levels deep"});
  for (const Case& c : cases) {
    const std::string message = input_error_of([&] { load_model(c.file); });
    EXPECT_NE(message.find("model file " + c.file.string()), std::string::npos) << message;
    EXPECT_NE(message.find(c.says), std::string::npos) << message;
  }
}

TEST(ModelImport, AChainWithinTheLimitStillImports) {
  const auto file = test::scratch_dir("import") / "chain.gltf";
  test::write_node_graph_gltf(file, test::node_chain(kMaxNodeDepth));
  EXPECT_EQ(load_model(file).nodes.size(), kMaxNodeDepth);
}

TEST(ModelImport, APlyHeaderThatNeverEndsIsRefusedAtOnce) {
  // Issue 22: these 38 bytes spun assimp forever and SIGTERM could not stop it.
  const auto start = std::chrono::steady_clock::now();
  const std::string message =
      input_error_of([] { load_model(seed_as_file("regression_ply_no_end_header")); });
  EXPECT_NE(message.find("its PLY header has no end_header line"), std::string::npos) << message;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(ModelImport, AFifoNamedAsABufferOrMaterialLibraryIsRefusedNotWaitedOn) {
  // Issue 22: assimp opened these with a blocking read and waited for a writer for ever.
  const auto dir = test::scratch_dir("fifo_model");
  ASSERT_EQ(::mkfifo((dir / "mesh.bin").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "wing.mtl").c_str(), 0600), 0);
  std::ofstream(dir / "wing.gltf")
      << R"({"asset":{"version":"2.0"},"buffers":[{"uri":"mesh.bin","byteLength":36}]})";
  std::ofstream(dir / "wing.obj") << "mtllib wing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "other.obj") << "mtllib missing.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(
      input_error_of([&] { load_model(dir / "wing.gltf"); }).find("its buffer 0 names 'mesh.bin'"),
      std::string::npos);
  EXPECT_NE(input_error_of([&] {
              load_model(dir / "wing.obj");
            }).find("its material library names 'wing.mtl'"),
            std::string::npos);
  // A missing library makes assimp try <name>.mtl: a FIFO there is refused too.
  std::filesystem::rename(dir / "wing.mtl", dir / "other.mtl");
  EXPECT_NE(input_error_of([&] {
              load_model(dir / "other.obj");
            }).find("its material library (assimp's fallback) names 'other.mtl'"),
            std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(ModelImport, AFaceWithoutVerticesIsRefusedNotAnAbortInAssimp) {
  // The fuzzer's finding: a PLY face of no vertices passed assimp's validation as a polygon
  // and its triangulation's assertion aborted the process.
  const std::string message =
      input_error_of([] { load_model(seed_as_file("regression_ply_face_without_vertices")); });
  EXPECT_NE(message.find("cannot be read by assimp"), std::string::npos) << message;
  EXPECT_NE(message.find("mNumIndices is 0"), std::string::npos) << message;
}

}  // namespace
}  // namespace papilio::io
