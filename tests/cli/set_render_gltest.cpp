// `render` with a [set] as a user runs it: a generated 1 M-triangle set read,
// planned round and drawn within the memory budget, and a texture past the
// set's bound refused by name.
#include <sys/resource.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "bench/generated_sets.h"
#include "io/export/gltf_writer.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

namespace fs = std::filesystem;

// Peak resident memory of the largest process this test has waited for, MiB.
double children_peak_mib() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

TEST(SetRenderGLTest, AMillionTriangleSetLoadsPlansAndDrawsWithinTheMemoryBudget) {
  const fs::path dir = fresh_folder("cli", "set_million");
  // A wall of 1 M triangles across the way at z = 4 (x -1.5..1.5 m, y -1..1 m):
  // the path's one waypoint lies behind it, so the planner must route round.
  io::write_gltf(bench::dense_wall(1'000'000), dir / "wall.glb", io::GltfFormat::glb);
  std::ofstream(dir / "scene.toml") << "[environment]\nground_height_m = -1.0\n"
                                    << "[set]\nfile = \"wall.glb\"\n"
                                    << "[[path.waypoint]]\nposition_m = [0.0, 0.0, 8.0]\n";
  const CommandResult r =
      run_papilio("render --quiet --size 320x180 --frames 0,120,240 --scene " +
                  (dir / "scene.toml").string() + " --output " + (dir / "f_####.png").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* frame : {"f_0000.png", "f_0120.png", "f_0240.png"})
    EXPECT_TRUE(fs::exists(dir / frame)) << frame;
  const double peak = children_peak_mib();
  std::printf("peak resident memory of the render: %.0f MiB\n", peak);
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the memory budget holds for the release build; ASan's shadow memory is extra";
#else
  // The budget: Embree's BVH, the mesh twice in GL (llvmpipe keeps its own
  // copy) and ours, a 320x180 render: 1.5 GiB (measured about 0.8).
  EXPECT_LT(peak, 1536.0);
#endif
}

TEST(SetRenderGLTest, ATextureOverTheSetsBoundIsRefusedNamingTheFile) {
  const fs::path dir = fresh_folder("cli", "set_texture");
  scene::Model set = bench::empty_model();
  scene::Mesh mesh;
  bench::add_box(mesh, {-0.5f, -1.0f, 3.0f}, {0.5f, 0.0f, 3.5f});
  bench::add_node(set, "crate", std::move(mesh));
  Image texture;
  texture.width = 8193;
  texture.height = 2;
  texture.rgba.assign(8193u * 2u * 4u, 200);
  set.textures.push_back(texture);
  set.materials[0].texture = 0;
  io::write_gltf(set, dir / "crate.glb", io::GltfFormat::glb);
  std::ofstream(dir / "scene.toml") << "[environment]\nground_height_m = -1.0\n"
                                    << "[set]\nfile = \"crate.glb\"\n";
  const CommandResult r =
      run_papilio("render --quiet --size 320x180 --frames 0 --scene " +
                  (dir / "scene.toml").string() + " --output " + (dir / "f_####.png").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("crate.glb"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("8193x2 px"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at most 8192 px"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "f_0000.png"));
}

}  // namespace
}  // namespace papilio::testing
