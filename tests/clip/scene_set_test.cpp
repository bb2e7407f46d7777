// The scene's [set] read and placed: kept nodes, scale, yaw and offset
// against positions worked out here, and the refusals that name the file.
#include "clip/scene_set.h"

#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "support/model_test_util.h"

namespace papilio::clip {
namespace {

// Two one-triangle objects; OBJ's `o` lines are the nodes assimp makes.
std::filesystem::path two_objects(const std::filesystem::path& dir) {
  const auto file = dir / "set.obj";
  std::ofstream(file) << "o stone\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n"
                      << "o fence\nv 2 0 0\nv 2 1 0\nv 2 0 1\nf 4 5 6\n";
  return file;
}

io::SceneConfig scene_with_set(const std::filesystem::path& dir) {
  io::SceneConfig s;
  s.source_dir = dir.string();
  s.set.file = "set.obj";
  return s;
}

TEST(SceneSet, KeepsTheNamedNodesAndPlacesThemByScaleYawAndOffset) {
  const auto dir = test::scratch_dir("scene_set");
  two_objects(dir);
  io::SceneConfig scene = scene_with_set(dir);
  const SceneSet all = load_scene_set(scene);
  ASSERT_EQ(all.solids.size(), 2u);
  EXPECT_EQ(all.triangles, 2u);
  scene.set.nodes = {"fence"};
  scene.set.scale = 2;
  scene.set.yaw_deg = 90;  // +z turns to +x: (x, y, z) -> (z, y, -x)
  scene.set.offset_m = {0.0, -1.0, 5.0};
  const SceneSet placed = load_scene_set(scene);
  ASSERT_EQ(placed.solids.size(), 1u);
  EXPECT_EQ(placed.solids[0].name, "fence");
  const std::vector<glm::vec3> expected = {{0, -1, 1}, {0, 1, 1}, {2, -1, 1}};
  ASSERT_EQ(placed.solids[0].positions_m.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_LT(glm::length(placed.solids[0].positions_m[k] - expected[k]), 1e-5f) << k;
  const auto world = scene_world(scene, &placed);
  EXPECT_EQ(world->triangle_count(), 1u);
  EXPECT_EQ(world->nearest({1.0, 0.0, 3.0}).name, "fence");
}

TEST(SceneSet, ANodeTheFileLacksIsRefusedNamingThoseItHas) {
  const auto dir = test::scratch_dir("scene_set");
  two_objects(dir);
  io::SceneConfig scene = scene_with_set(dir);
  scene.set.nodes = {"gate"};
  try {
    load_scene_set(scene);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* part : {"set.obj", "'gate'", "'stone'", "'fence'"})
      EXPECT_NE(m.find(part), std::string::npos) << part << "\n" << m;
  }
}

TEST(SceneSet, AVertexFarOutIsRefusedNamingTheNode) {
  const auto dir = test::scratch_dir("scene_set");
  io::SceneConfig scene = scene_with_set(dir);
  std::ofstream(dir / "set.obj") << "o rock\nv 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 3\n";
  scene.set.scale = 1e4;
  scene.set.offset_m = {0.0, 0.0, 9.5e4};  // the vertex at z = 1 lands at 1.05e5
  try {
    load_scene_set(scene);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    for (const char* part : {"set.obj", "'rock'", "105000", "+-100000 m"})
      EXPECT_NE(m.find(part), std::string::npos) << part << "\n" << m;
  }
  scene.set.offset_m = {0.0, 0.0, 8e4};
  EXPECT_EQ(load_scene_set(scene).triangles, 1u);
}

TEST(SceneSet, AMissingFileIsRefusedNamingIt) {
  const auto dir = test::scratch_dir("scene_set");
  io::SceneConfig scene = scene_with_set(dir);
  try {
    scene_world(scene);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("set.obj"), std::string::npos) << e.what();
  }
  io::SceneConfig none;
  EXPECT_EQ(scene_world(none)->triangle_count(), 0u);  // only the ground
}

}  // namespace
}  // namespace papilio::clip

namespace papilio::clip {
namespace {

TEST(SceneSet, ANameSeveralNodesShareKeepsThemAll) {
  // glTF allows a name twice (OBJ's reader merges them, papilio's writer
  // makes them unique): fence, gate, fence, each with one triangle.
  const auto dir = test::scratch_dir("scene_set");
  // Three float vertices (0,0,0) (1,0,0) (0,1,0) and the indices 0 1 2, base64.
  const std::string buffer = "AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA=";
  std::ofstream(dir / "set.gltf")
      << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0,1,2]}],)"
      << R"("nodes":[{"name":"fence","mesh":0},{"name":"gate","mesh":0,"translation":[2,0,0]},)"
      << R"({"name":"fence","mesh":0,"translation":[4,0,0]}],)"
      << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
      << R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
      << R"("min":[0,0,0],"max":[1,1,0]},{"bufferView":1,"componentType":5123,"count":3,)"
      << R"("type":"SCALAR"}],"bufferViews":[{"buffer":0,"byteLength":36},)"
      << R"({"buffer":0,"byteOffset":36,"byteLength":6}],)"
      << R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)" << buffer
      << R"("}]})";
  io::SceneConfig scene = scene_with_set(dir);
  scene.set.file = "set.gltf";
  scene.set.nodes = {"fence"};
  const SceneSet s = load_scene_set(scene);
  EXPECT_EQ(s.triangles, 2u);
  for (const world::SolidMesh& m : s.solids) EXPECT_EQ(m.name, "fence");
}

}  // namespace
}  // namespace papilio::clip
