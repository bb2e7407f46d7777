#include "io/model/obj_structure.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io::detail {
namespace {

std::vector<std::string> references(const std::string& obj) {
  std::vector<std::string> out;
  for (const ExternalFile& file : obj_external_files(obj, "models/wing.obj", "model file wing.obj"))
    out.push_back(file.reference);
  return out;
}

TEST(ObjStructure, EachMtllibLineNamesTheRestOfItsLineThenAssimpsFallback) {
  EXPECT_EQ(references("mtllib a.mtl\r\nv 0 0 0\n  mtllib\tmy materials.mtl\nf 1 1 1"),
            (std::vector<std::string>{"a.mtl", "my materials.mtl", "wing.mtl"}));
}

TEST(ObjStructure, NoMtllibNamesNothingAndLookAlikesAreNotDirectives) {
  EXPECT_TRUE(references("v 0 0 0\nmtllibx a.mtl\nmtllib\n# mtllib b.mtl\nusemtl c\n").empty());
}

TEST(ObjStructure, MoreLibrariesThanTheBoundAreRefused) {
  std::string obj;
  for (std::size_t i = 0; i <= kMaxExternalFiles; ++i) obj += "mtllib a.mtl\n";
  const std::string message = papilio::testing::input_error_of([&] { references(obj); });
  EXPECT_NE(message.find("model file wing.obj names more than 4096 material libraries"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace papilio::io::detail
