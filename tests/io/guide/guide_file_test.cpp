// Guides as a DCC tool exports them: a CSV curve (columns by name) and a node's
// animated translation in a GLB, under an offset parent; and their exit-2 cases.
#include "io/guide/guide_file.h"

#include <fstream>

#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <assimp/Exporter.hpp>

#include "support/command_line.h"
#include "support/input_error_of.h"

namespace papilio::io {
namespace {

namespace fs = std::filesystem;
using testing::input_error_of;

TEST(GuideFile, ReadsCsvColumnsByNameInAnyOrder) {
  const auto keys = parse_guide_csv("z,t,y,x,note\n0,0,0,0,start\n2,1,0.5,-1,\n", "g.csv");
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[1].t_s, 1.0);
  EXPECT_EQ(keys[1].position_m, glm::dvec3(-1, 0.5, 2));
}

TEST(GuideFile, BadCsvNamesTheFileLineAndColumn) {
  EXPECT_NE(input_error_of([] { parse_guide_csv("t,x,z\n0,0,0\n", "g.csv"); })
                .find("g.csv: the header has no column 'y' (a guide has columns t,x,y,z; the "
                      "header is 't,x,z')"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              parse_guide_csv("t,x,y,z\n0,0,0,0\n1,0,abc,0\n", "g.csv");
            }).find("g.csv:3"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              parse_guide_csv("t,x,y,z\n-1,0,0,0\n", "g.csv");
            }).find("g.csv:2: t must be in [0, 3600], got -1"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              parse_guide_csv("t,x,y,z\n0,0,1e9,0\n", "g.csv");
            }).find("y must be in [-10000, 10000]"),
            std::string::npos);
}

TEST(GuideFile, ACsvWithAByteOrderMarkReads) {
  const fs::path file = testing::fresh_folder("io", "guide_bom") / "g.csv";
  std::ofstream(file, std::ios::binary) << "\xEF\xBB\xBFt,x,y,z\r\n0,0,0,0\r\n1,2,0,0\r\n";
  const auto keys = read_guide(file, "");
  ASSERT_EQ(keys.size(), 2u);
  EXPECT_EQ(keys[1].position_m.x, 2.0);
}

TEST(GuideFile, AColumnTwiceNamesTheFileAndTheColumn) {
  EXPECT_EQ(input_error_of([] { parse_guide_csv("t,x,y,z,x\n0,0,0,0,1\n", "g.csv"); }),
            "g.csv: the header has column 'x' more than once, as columns 2 and 5 (a guide has "
            "columns t,x,y,z, each once)");
}

TEST(GuideFile, NumbersInMessagesAreShortAndExact) {
  EXPECT_NE(input_error_of([] {
              parse_guide_csv("t,x,y,z\n0,1e308,0,0\n", "g.csv");
            }).find("g.csv:2: x must be in [-10000, 10000], got 1e+308"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              parse_guide_csv("t,x,y,z\n3600.0000001,0,0,0\n", "g.csv");
            }).find("t must be in [0, 3600], got 3600.0000001"),
            std::string::npos);
}

TEST(GuideFile, AnotherExtensionNamesTheFormatsAGuideMayHave) {
  const fs::path dir = testing::fresh_folder("io", "guide_extension");
  for (const char* name : {"g.txt", "guide", "g.obj"}) {
    std::ofstream(dir / name) << "t,x,y,z\n0,0,0,0\n";
    for (const char* node : {"", "Guide"}) {
      const std::string message = input_error_of([&] { read_guide(dir / name, node); });
      EXPECT_NE(message.find("guide file " + (dir / name).string() +
                             ": a guide's extension is .csv (columns t,x,y,z), or .glb, .gltf "
                             "or .fbx (a node's animated translation); got "),
                std::string::npos)
          << message;
    }
  }
  EXPECT_NE(input_error_of([&] { read_guide(dir / "g.txt", ""); }).find("got '.txt'"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { read_guide(dir / "guide", ""); }).find("got none"),
            std::string::npos);
  // Upper case is the same extension.
  std::ofstream(dir / "G.CSV") << "t,x,y,z\n0,0,0,0\n";
  EXPECT_EQ(read_guide(dir / "G.CSV", "").size(), 1u);
}

// A GLB with an empty "Guide" under a parent lifted 1 m, keyed at 0, 0.5 and 1 s.
fs::path write_guide_glb(const fs::path& dir) {
  aiScene scene;
  scene.mRootNode = new aiNode("Rig");
  aiMatrix4x4::Translation(aiVector3D(0, 1, 0), scene.mRootNode->mTransformation);
  auto* guide = new aiNode("Guide");
  scene.mRootNode->addChildren(1, &guide);
  // assimp's glTF exporter wants a material and a mesh somewhere in the scene.
  scene.mNumMaterials = 1;
  scene.mMaterials = new aiMaterial* [1] { new aiMaterial() };
  auto* mesh = new aiMesh();
  mesh->mNumVertices = 3;
  mesh->mVertices = new aiVector3D[3]{{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}};
  mesh->mNumFaces = 1;
  mesh->mFaces = new aiFace[1];
  mesh->mFaces[0].mNumIndices = 3;
  mesh->mFaces[0].mIndices = new unsigned[3]{0, 1, 2};
  mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
  scene.mNumMeshes = 1;
  scene.mMeshes = new aiMesh* [1] { mesh };
  scene.mRootNode->mNumMeshes = 1;
  scene.mRootNode->mMeshes = new unsigned[1]{0};
  auto* channel = new aiNodeAnim();
  channel->mNodeName = aiString("Guide");
  channel->mNumPositionKeys = 3;
  channel->mPositionKeys =
      new aiVectorKey[3]{{0.0, {0, 0, 0}}, {12.0, {0.5f, 0, 1}}, {24.0, {1, 0.25f, 2}}};
  auto* animation = new aiAnimation();
  animation->mName = aiString("fly");
  animation->mTicksPerSecond = 24;
  animation->mDuration = 24;
  animation->mNumChannels = 1;
  animation->mChannels = new aiNodeAnim* [1] { channel };
  scene.mNumAnimations = 1;
  scene.mAnimations = new aiAnimation* [1] { animation };
  const fs::path file = dir / "guide.glb";
  Assimp::Exporter exporter;
  EXPECT_EQ(exporter.Export(&scene, "glb2", file.string()), AI_SUCCESS)
      << exporter.GetErrorString();
  return file;
}

TEST(GuideFile, ReadsANodesAnimatedTranslationInWorldSpaceAtItsKeyTimes) {
  const fs::path dir = testing::fresh_folder("io", "guide_glb");
  const auto keys = read_guide(write_guide_glb(dir), "Guide");
  ASSERT_EQ(keys.size(), 3u);
  EXPECT_NEAR(keys[1].t_s, 0.5, 1e-6);
  EXPECT_NEAR(keys[2].t_s, 1.0, 1e-6);
  // The parent's 1 m lift is in the world position.
  EXPECT_NEAR(keys[0].position_m.y, 1.0, 1e-6);
  EXPECT_NEAR(keys[2].position_m.x, 1.0, 1e-6);
  EXPECT_NEAR(keys[2].position_m.y, 1.25, 1e-6);
  EXPECT_NEAR(keys[2].position_m.z, 2.0, 1e-6);
}

TEST(GuideFile, AMissingOrStillNodeNamesTheAnimatedOnes) {
  const fs::path dir = testing::fresh_folder("io", "guide_glb_bad");
  const fs::path file = write_guide_glb(dir);
  EXPECT_NE(input_error_of([&] { read_guide(file, "Target"); })
                .find("node 'Target': no node of that name (nodes with animated translation: "
                      "'Guide')"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] {
              read_guide(file, "Rig");
            }).find("node 'Rig': the node has no animated translation"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { read_guide(file, ""); }).find("name the animated node"),
            std::string::npos);
  std::ofstream(dir / "fake.glb") << "not a glb at all";
  EXPECT_NE(input_error_of([&] {
              read_guide(dir / "fake.glb", "Guide");
            }).find("guide file " + (dir / "fake.glb").string() + " is not a GLB"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::io
