#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "io/model/model_import.h"
#include "support/model_test_util.h"
#include "tools/butterfly_model.h"

namespace papilio::tools {
namespace {

std::filesystem::path scratch_dir() { return test::scratch_dir("make_butterfly"); }

int run(const std::string& arguments) {
  const int status =
      std::system((std::string(MAKE_BUTTERFLY_EXE) + " " + arguments + " 2>/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<char> bytes_of(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

float wing_span_m(const scene::Model& model, const std::string& wing) {
  float span = 0.0f;
  for (const scene::ModelNode& node : model.nodes) {
    if (node.name != wing) continue;
    for (const int m : node.meshes) {
      for (const scene::Vertex& v : model.meshes[m].vertices)
        span = std::max(span, std::abs(v.position.x));
    }
  }
  return span;
}

TEST(MakeButterfly, SameOptionsGiveTheSameBytes) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run("--out " + (dir / "a.glb").string()), 0);
  ASSERT_EQ(run("--out " + (dir / "b.glb").string()), 0);
  const std::vector<char> a = bytes_of(dir / "a.glb");
  EXPECT_GT(a.size(), 10000u);
  EXPECT_LT(a.size(), 300000u);  // keep the committed asset modest
  EXPECT_EQ(a, bytes_of(dir / "b.glb"));
}

TEST(MakeButterfly, CommittedAssetMatchesTheGenerator) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run("--out " + (dir / "butterfly.glb").string()), 0);
  EXPECT_EQ(bytes_of(dir / "butterfly.glb"),
            bytes_of(std::filesystem::path(PAPILIO_SOURCE_DIR) / "assets" / "butterfly.glb"))
      << "regenerate with: make_butterfly --out assets/butterfly.glb";
}

TEST(MakeButterfly, WingLengthOptionIsHonoured) {
  const auto dir = scratch_dir();
  ASSERT_EQ(run("--wing-length-m 0.04 --out " + (dir / "small.glb").string()), 0);
  const scene::Model model = io::load_model(dir / "small.glb");
  EXPECT_NEAR(wing_span_m(model, "wing_left"), 0.04, 1e-4);
  EXPECT_NEAR(wing_span_m(model, "wing_right"), 0.04, 1e-4);
}

TEST(MakeButterfly, BadOptionsExitWithCode2) {
  const auto dir = scratch_dir();
  EXPECT_EQ(run("--wing-length-m banana --out " + (dir / "x.glb").string()), 2);
  EXPECT_EQ(run("--wing-length-m -1 --out " + (dir / "x.glb").string()), 2);
  EXPECT_EQ(run("--colour red"), 2);
  EXPECT_EQ(run("--out " + (dir / "x.obj").string()), 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.glb"));
}

TEST(ButterflyModel, SpanAndPivotsInMemory) {
  const scene::Model model = make_butterfly_model({});
  EXPECT_NEAR(wing_span_m(model, "wing_left"), 0.055, 1e-6);
  for (const scene::ModelNode& node : model.nodes) {
    EXPECT_LT(node.parent, &node - model.nodes.data()) << node.name;  // parents first
  }
  // Rotating the left wing by +theta about +Z raises its tip; the right wing by -theta.
  const glm::vec4 tip_left(0.055f, 0.0f, 0.0f, 1.0f);
  const float theta = 0.5f;
  const glm::mat4 rz_left = glm::mat4(glm::vec4(std::cos(theta), std::sin(theta), 0, 0),
                                      glm::vec4(-std::sin(theta), std::cos(theta), 0, 0),
                                      glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
  EXPECT_GT((rz_left * tip_left).y, 0.0f);
  const glm::mat4 rz_right = glm::transpose(rz_left);  // rotation by -theta
  EXPECT_GT((rz_right * glm::vec4(-0.055f, 0.0f, 0.0f, 1.0f)).y, 0.0f);
}

}  // namespace
}  // namespace papilio::tools
