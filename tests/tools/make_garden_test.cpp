// The shipped garden (assets/garden.glb): regenerated to the same bytes, read
// back by the model reader as a set is, and holding what docs/set.md says.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "io/model/model_import.h"
#include "support/model_test_util.h"
#include "tools/garden_model.h"

namespace papilio::tools {
namespace {

int run(const std::string& arguments) {
  const int status =
      std::system((std::string(MAKE_GARDEN_EXE) + " " + arguments + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<char> bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::filesystem::path kAsset =
    std::filesystem::path(PAPILIO_SOURCE_DIR) / "assets" / "garden.glb";

TEST(MakeGarden, CommittedAssetMatchesTheGenerator) {
  const std::filesystem::path dir = test::scratch_dir("make_garden");
  ASSERT_EQ(run("--out " + (dir / "garden.glb").string()), 0);
  EXPECT_EQ(bytes_of(dir / "garden.glb"), bytes_of(kAsset))
      << "regenerate with: make_garden --out assets/garden.glb";
  // A few hundred KB at most (issue "A world to fly in").
  EXPECT_LT(std::filesystem::file_size(kAsset), 300u * 1024u);
}

TEST(MakeGarden, BadOptionsExitWithCode2) {
  EXPECT_EQ(run("--seed -1"), 2);
  EXPECT_EQ(run("--flowers 3"), 2);
  EXPECT_EQ(run("--out garden.txt"), 2);
}

// What the model reader gives back: the nodes, the cut-out materials and
// their sRGB textures, and flowers of several heights.
TEST(MakeGarden, TheAssetReadsBackAsTheSetDocsDescribe) {
  const scene::Model m = io::load_model(kAsset);
  std::set<std::string> names;
  for (const scene::ModelNode& n : m.nodes) names.insert(n.name);
  for (const char* name : {"bed", "stone", "fence", "flower_01", "flower_18"})
    EXPECT_TRUE(names.count(name)) << name;
  int cut_out = 0, textured = 0;
  for (const scene::Material& material : m.materials) {
    cut_out += material.alpha_cutoff > 0 && material.double_sided;
    textured += material.texture >= 0;
  }
  EXPECT_EQ(cut_out, 5);  // the leaves and four petal colours
  EXPECT_EQ(textured, 5);
  ASSERT_EQ(m.textures.size(), 2u);
  for (const Image& t : m.textures) {
    EXPECT_EQ(t.width, 64);
    // Cut out: some texels kept, some not.
    int kept = 0;
    for (std::size_t i = 3; i < t.rgba.size(); i += 4) kept += t.rgba[i] > 127;
    EXPECT_GT(kept, 64 * 64 / 4);
    EXPECT_LT(kept, 64 * 64 * 9 / 10);
  }
  // Flower heads from 0.3 to 0.85 m: the tallest and lowest stem tops differ by 20 cm or more.
  float lowest = 1e9f, highest = -1e9f;
  for (const scene::ModelNode& n : m.nodes) {
    if (n.name.rfind("flower_", 0) != 0) continue;
    float top = -1e9f;
    for (int mesh : n.meshes)
      if (m.meshes[static_cast<std::size_t>(mesh)].name.find("_stem") != std::string::npos)
        for (const scene::Vertex& v : m.meshes[static_cast<std::size_t>(mesh)].vertices)
          top = std::max(top, v.position.y);
    lowest = std::min(lowest, top);
    highest = std::max(highest, top);
  }
  EXPECT_GE(lowest, 0.29f);
  EXPECT_LE(highest, 0.87f);
  EXPECT_GT(highest - lowest, 0.2f);
}

}  // namespace
}  // namespace papilio::tools
