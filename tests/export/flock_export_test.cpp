// papilio export of a flock (docs/flocks.md): every butterfly its own node
// tree in one glTF, its own .chan, each placed exactly as the renderer draws
// it (clip::bake_cast and scene::butterfly_node_transforms, to 1e-5).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>

#include "clip/cast.h"
#include "export/export_test_support.h"
#include "io/export/chan_writer.h"
#include "scene/frame_builder.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

constexpr double kTol = 1e-5;
constexpr int kMembers = 4;
const std::vector<std::string> kScene = {"simulation.duration_s=1", "flock.count=4"};
const std::string kSceneArgs = " --set simulation.duration_s=1 --set flock.count=4";

// The flock as render and export bake it, frames 0-60 at 60 fps.
struct ExpectedFlock {
  ExpectedExport e = expected_export(kScene, 60, 0, 60);
  scene::Cast cast;
  ExpectedFlock() {
    anim::BakeOptions bake;
    bake.fps = 60;
    bake.first_frame = 0;
    bake.last_frame = 60;
    cast = clip::bake_cast(e.scene, clip::clip_flight(e.scene, ""), bake);
  }
  glm::dmat4 node_world(int member, int node, std::size_t k) const {
    const scene::CastMember& m = cast.members[static_cast<std::size_t>(member)];
    return glm::dmat4(scene::butterfly_node_transforms(e.model, e.binding, m.track.poses[k],
                                                       m.scale)[static_cast<std::size_t>(node)]);
  }
};

std::string member(int k) {
  char name[48];
  std::snprintf(name, sizeof name, "flock_%04d", k);
  return name;
}

TEST(ExportFlock, EveryButterflyIsItsOwnNodeTreeWhereTheRendererDrawsIt) {
  const auto dir = fresh_folder("export", "flock_glb");
  const CommandResult r =
      run_papilio("export --format glb --out " + (dir / "flock.glb").string() + kSceneArgs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ExpectedFlock x;
  ASSERT_EQ(x.cast.members.size(), static_cast<std::size_t>(kMembers));
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile((dir / "flock.glb").string(), 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  EXPECT_EQ(s->mNumMeshes, x.e.model.meshes.size());  // shared by every copy
  ASSERT_EQ(s->mNumAnimations, 1u);
  const aiAnimation& a = *s->mAnimations[0];
  double worst = 0;
  for (int m = 0; m < kMembers; ++m) {
    const aiNode* group = s->mRootNode->FindNode(member(m).c_str());
    ASSERT_NE(group, nullptr) << member(m);
    const aiNode* body = s->mRootNode->FindNode((member(m) + "_body").c_str());
    const aiNode* left = s->mRootNode->FindNode((member(m) + "_wing_left").c_str());
    ASSERT_TRUE(body && left) << member(m);
    // The copy hangs under its own group node.
    bool under = false;
    for (const aiNode* n = body; n != nullptr; n = n->mParent) under |= n == group;
    EXPECT_TRUE(under) << member(m);
    const aiNodeAnim* ch = channel_for(a, member(m) + "_body");
    ASSERT_NE(ch, nullptr);
    EXPECT_EQ(ch->mNumPositionKeys, 61u);
    EXPECT_EQ(ch->mNumScalingKeys, 61u);  // its size, which the wings inherit
    EXPECT_NEAR(ch->mScalingKeys[30].mValue.x, x.cast.members[static_cast<std::size_t>(m)].scale,
                kTol);
    for (unsigned k = 0; k <= 60; k += 6) {
      worst = std::max(worst, max_abs_diff(animated_world(*s, a, body, k),
                                           x.node_world(m, x.e.binding.body, k)));
      worst = std::max(worst, max_abs_diff(animated_world(*s, a, left, k),
                                           x.node_world(m, x.e.binding.left_wing, k)));
    }
  }
  EXPECT_LT(worst, kTol);
  // The members differ: each flies its own flight.
  EXPECT_GT(
      max_abs_diff(x.node_world(0, x.e.binding.body, 60), x.node_world(1, x.e.binding.body, 60)),
      1e-3);
  std::filesystem::remove_all(dir);
}

TEST(ExportFlock, ChanWritesTheCameraAndEveryBody) {
  const auto dir = fresh_folder("export", "flock_chan");
  const CommandResult r =
      run_papilio("export --format chan --out " + (dir / "f.chan").string() + kSceneArgs);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ExpectedFlock x;
  EXPECT_TRUE(std::filesystem::exists(dir / "f_camera.chan"));
  EXPECT_FALSE(std::filesystem::exists(dir / "f_body.chan"));
  for (int m = 0; m < kMembers; ++m) {
    std::ifstream in(dir / ("f_" + member(m) + ".chan"));
    ASSERT_TRUE(in) << member(m);
    std::stringstream text;
    text << in.rdbuf();
    const std::vector<io::ChanRow> rows = io::parse_chan(text.str());
    ASSERT_EQ(rows.size(), 61u);
    for (std::size_t k = 0; k < rows.size(); k += 10) {
      const glm::dvec3 p =
          x.cast.members[static_cast<std::size_t>(m)].track.poses[k].body_position_m;
      EXPECT_NEAR(rows[k].translation_m.z, p.z, 1e-6);
      EXPECT_NEAR(rows[k].translation_m.y, p.y, 1e-6);
    }
  }
  std::filesystem::remove_all(dir);
}

// [[butterfly_instance]] tables export under their own names.
TEST(ExportFlock, InstancesAreNodeTreesNamedAfterTheirTables) {
  const auto dir = fresh_folder("export", "instances");
  std::ofstream(dir / "scene.toml") << "[simulation]\nduration_s = 1\n"
                                       "[[butterfly_instance]]\nname = \"lead\"\n"
                                       "[[butterfly_instance]]\nname = \"wing-man\"\n"
                                       "start_m = [0.4, 0, -0.3]\n";
  const CommandResult r = run_papilio("export --scene " + (dir / "scene.toml").string() +
                                      " --format glb --out " + (dir / "i.glb").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile((dir / "i.glb").string(), 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  for (const char* node : {"lead", "lead_body", "wing-man", "wing-man_wing_left"})
    EXPECT_NE(s->mRootNode->FindNode(node), nullptr) << node;
  const aiNodeAnim* ch = channel_for(*s->mAnimations[0], "wing-man_body");
  ASSERT_NE(ch, nullptr);
  EXPECT_NEAR(ch->mPositionKeys[0].mValue.x, 0.4, kTol);  // at its start
  EXPECT_NEAR(ch->mPositionKeys[0].mValue.z, -0.3, kTol);
  std::filesystem::remove_all(dir);
}

TEST(ExportFlock, TooManyKeysInAllIsExitTwoAndWritesNothing) {
  const auto dir = fresh_folder("export", "flock_big");
  const CommandResult r =
      run_papilio("export --format glb --set flock.count=400 --out " + (dir / "f.glb").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("flock.count 400 x frames 0-1200 are 480400"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace papilio::testing
