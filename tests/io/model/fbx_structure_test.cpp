#include "io/model/fbx_structure.h"

#include <string>

#include <gtest/gtest.h>

#include "fbx_test_files.h"
#include "support/input_error_of.h"

namespace papilio::io::detail {
namespace {

using papilio::testing::input_error_of;

std::string check(const std::string& bytes) {
  return input_error_of([&] { check_fbx_structure(bytes, "model file f.fbx"); });
}

const std::string kAsciiHeader =
    "; FBX 7.4.0 project file\nFBXHeaderExtension:  {\n\tFBXVersion: 7400\n}\n";

TEST(FbxStructure, AsciiBlocksNestedDeeperThanTheLimitAreRefused) {
  // Issue 22: 200,000 nested blocks overflowed assimp's recursive parser.
  std::string text = kAsciiHeader;
  for (int i = 0; i < 200'000; ++i) text += "A: {";
  for (int i = 0; i < 200'000; ++i) text += "}";
  const std::string message = check(text);
  EXPECT_NE(message.find("model file f.fbx: FBX records nested more than 1000 levels deep"),
            std::string::npos)
      << message;
  std::string within = kAsciiHeader;
  for (int i = 0; i < 999; ++i) within += "A: {";
  for (int i = 0; i < 999; ++i) within += "}";
  EXPECT_EQ(check(within), "no InputError");
}

TEST(FbxStructure, BracesInStringsAndCommentsDoNotNest) {
  std::string text =
      kAsciiHeader + "; " + std::string(5000, '{') + "\nName: \"" + std::string(5000, '{') + "\"\n";
  EXPECT_EQ(check(text), "no InputError");
}

TEST(FbxStructure, AsciiModelsLinkedInACycleAreRefused) {
  // assimp builds nodes by following Model links from the root, with no cycle check.
  const std::string text = kAsciiHeader +
                           "Objects:  {\n\tModel: 100, \"Model::a\", \"Null\" {\n\t}\n"
                           "\tModel: 200, \"Model::b\", \"Null\" {\n\t}\n}\n"
                           "Connections:  {\n\tC: \"OO\",100,0\n\tC: \"OO\",200,100\n"
                           "\tC: \"OO\",100,200\n}\n";
  const std::string message = check(text);
  EXPECT_NE(message.find("Model 100 'Model::a' is its own ancestor"), std::string::npos) << message;
}

TEST(FbxStructure, PropertyLinksAreNotNodeLinks) {
  const std::string text = kAsciiHeader +
                           "Objects:  {\n\tModel: 100, \"Model::a\", \"Null\" {\n\t}\n}\n"
                           "Connections:  {\n\tC: \"OO\",100,0\n\tC: \"OP\",100,100, \"X\"\n}\n";
  EXPECT_EQ(check(text), "no InputError");
}

TEST(FbxStructure, BinaryRecordsNestedDeeperThanTheLimitAreRefused) {
  const std::string message = check(test::binary_fbx({test::nested_fbx_nodes(2000)}));
  EXPECT_NE(message.find("FBX records nested more than 1000 levels deep"), std::string::npos)
      << message;
  EXPECT_EQ(check(test::binary_fbx({test::nested_fbx_nodes(999)})), "no InputError");
}

TEST(FbxStructure, BinaryModelLinksAreCheckedForCyclesAndDepth) {
  // The root counts as a level: assimp builds it as the top node.
  EXPECT_EQ(check(test::binary_fbx(test::model_chain_fbx(999, false))), "no InputError");
  EXPECT_NE(check(test::binary_fbx(test::model_chain_fbx(3, true))).find("is its own ancestor"),
            std::string::npos);
  EXPECT_NE(check(test::binary_fbx(test::model_chain_fbx(1000, false)))
                .find("nodes nested more than 1000 levels deep"),
            std::string::npos);
}

TEST(FbxStructure, ATruncatedOrGarbledFileEndsTheScanWithoutComplaint) {
  // assimp refuses these itself; the check only must not read past the bytes.
  const std::string file = test::binary_fbx(test::model_chain_fbx(3, true));
  for (std::size_t cut = 0; cut < file.size(); cut += 7) {
    const std::string message = check(file.substr(0, cut));
    EXPECT_TRUE(message == "no InputError" || message.find("own ancestor") != std::string::npos)
        << cut << ": " << message;
  }
}

}  // namespace
}  // namespace papilio::io::detail
