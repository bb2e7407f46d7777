// Blender reads papilio's exports: the .glb's body world position
// at several frames matches the Track, and `export --format fbx` (Blender's
// FBX exporter) keeps all 61 keys of a 1 s, 60 fps run (frames 0-60), read
// back by assimp and by Blender (whose FBX re-import starts at frame 1), with
// the values. Skipped with a visible notice where `blender` is not on PATH.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Importer.hpp>
#include <nlohmann/json.hpp>

#include "export/blender_test_support.h"
#include "export/export_test_support.h"
#include "support/command_line.h"

namespace papilio::testing {
namespace {

class BlenderExport : public BlenderTest {
 protected:
  // Runs the Blender check script; prints its per-frame lines (the recorded result).
  void check_in_blender(const std::filesystem::path& file, const ExpectedExport& e,
                        int frame_offset, const std::filesystem::path& dir) const;
};

void BlenderExport::check_in_blender(const std::filesystem::path& file, const ExpectedExport& e,
                                     int frame_offset, const std::filesystem::path& dir) const {
  nlohmann::json expected;
  expected["fps"] = e.track.fps;
  expected["frame_offset"] = frame_offset;
  expected["body"] = "body";
  expected["tolerance_m"] = 1e-5;
  for (const std::int64_t f : {0, 1, 7, 15, 30, 45, 59, 60}) {
    if (f < e.track.first_frame ||
        f >= e.track.first_frame + static_cast<std::int64_t>(e.track.poses.size()))
      continue;
    const glm::dvec3 p = e.pose(f).body_position_m;
    expected["frames"][std::to_string(f)] = {p.x, p.y, p.z};
  }
  const auto expected_file = dir / "expected.json";
  std::ofstream(expected_file) << expected.dump(1);
  const CommandResult r =
      run_blender_script("blender_check_body.py", file.string() + " " + expected_file.string());
  std::string lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("check_body:", 0) == 0) lines += line + "\n";
  std::cout << lines;
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(lines.find("\"ok\": true"), std::string::npos) << r.out;
}

TEST_F(BlenderExport, GlbBodyWorldPositionMatchesTheTrack) {
  const auto dir = scratch_folder("glb");
  const CommandResult e = run_papilio("export --format glb --out " + (dir / "flight.glb").string() +
                                      " --set simulation.duration_s=1");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  // glTF key time k / fps lands on Blender frame k when the scene runs at the export fps.
  check_in_blender(dir / "flight.glb", expected_export({"simulation.duration_s=1"}, 60, 0, 60), 0,
                   dir);
  std::filesystem::remove_all(dir);
}

TEST_F(BlenderExport, FbxKeeps61Of61KeysAndTheValues) {
  const auto dir = scratch_folder("fbx");
  const auto fbx = dir / "flight.fbx";
  const CommandResult e = run_papilio("export --format fbx --fps 60 --out " + fbx.string() +
                                      " --set simulation.duration_s=1");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  std::cout << e.err;
  EXPECT_NE(e.err.find("61 of 61 keys"), std::string::npos) << e.err;
  std::vector<std::string> files;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    files.push_back(f.path().filename().string());
  EXPECT_EQ(files, std::vector<std::string>{"flight.fbx"});

  // assimp reads Blender's FBX: 61 keys on the body, 1 frame apart.
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(fbx.string(), 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  ASSERT_GE(s->mNumAnimations, 1u);
  const aiAnimation& a = *s->mAnimations[0];
  unsigned body_keys = 0;
  double step_s = 0;
  for (unsigned i = 0; i < a.mNumChannels; ++i) {
    const std::string name = a.mChannels[i]->mNodeName.C_Str();
    if (name.rfind("body", 0) == 0 && a.mChannels[i]->mNumPositionKeys > body_keys) {
      body_keys = a.mChannels[i]->mNumPositionKeys;
      step_s = (a.mChannels[i]->mPositionKeys[1].mTime - a.mChannels[i]->mPositionKeys[0].mTime) /
               (a.mTicksPerSecond > 0 ? a.mTicksPerSecond : 1.0);
    }
  }
  EXPECT_EQ(body_keys, 61u);
  EXPECT_NEAR(step_s, 1.0 / 60.0, 1e-6);

  // Blender re-imports it with the animation starting at frame 1: papilio frame k is Blender frame
  // k + 1.
  check_in_blender(fbx, expected_export({"simulation.duration_s=1"}, 60, 0, 60), 1, dir);
  std::filesystem::remove_all(dir);
}

// A flock's FBX: Blender re-imports every butterfly's body with all its keys.
TEST_F(BlenderExport, AFlocksFbxKeepsEveryButterfly) {
  const auto dir = scratch_folder("fbx_flock");
  const auto fbx = dir / "flock.fbx";
  const CommandResult e = run_papilio("export --format fbx --fps 60 --out " + fbx.string() +
                                      " --set simulation.duration_s=1 --set flock.count=3");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.err.find("61 of 61 keys"), std::string::npos) << e.err;
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(fbx.string(), 0);
  ASSERT_NE(s, nullptr) << importer.GetErrorString();
  ASSERT_GE(s->mNumAnimations, 1u);
  const aiAnimation& a = *s->mAnimations[0];
  for (const std::string member : {"flock_0000", "flock_0001", "flock_0002"}) {
    unsigned keys = 0;
    for (unsigned i = 0; i < a.mNumChannels; ++i)
      if (std::string(a.mChannels[i]->mNodeName.C_Str()).rfind(member + "_body", 0) == 0)
        keys = std::max(keys, a.mChannels[i]->mNumPositionKeys);
    EXPECT_EQ(keys, 61u) << member;
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace papilio::testing
