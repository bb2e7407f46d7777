// Several butterflies' models in one (scene/model_merge.h): every index moves
// past the first model's, and each binding keeps to its own nodes.
#include "scene/model_merge.h"

#include <gtest/gtest.h>

namespace papilio::scene {
namespace {

Model two_node_model(const std::string& prefix) {
  Model m;
  m.nodes.push_back({prefix + "body", -1, glm::mat4(1.0f), {0}});
  m.nodes.push_back({prefix + "wing", 0, glm::mat4(1.0f), {1}});
  m.meshes.resize(2);
  m.meshes[1].material = 1;
  m.materials.resize(2);
  m.materials[1].texture = 0;
  m.textures.resize(1);
  return m;
}

TEST(ModelMerge, AppendedIndicesMovePastTheFirstModels) {
  Model merged = two_node_model("a_");
  const ModelBinding a{0, 1, 1, 0, 2};
  const ModelBinding b = append_model(merged, two_node_model("b_"), {0, 1, 1, 0, -1});
  ASSERT_EQ(merged.nodes.size(), 4u);
  EXPECT_EQ(merged.nodes[3].name, "b_wing");
  EXPECT_EQ(merged.nodes[3].parent, 2);
  EXPECT_EQ(merged.nodes[2].parent, -1);
  EXPECT_EQ(merged.nodes[3].meshes, std::vector<int>{3});
  EXPECT_EQ(merged.meshes[3].material, 3);
  EXPECT_EQ(merged.materials[3].texture, 1);
  EXPECT_EQ(merged.materials[2].texture, -1);  // none stays none
  EXPECT_EQ(merged.textures.size(), 2u);
  EXPECT_EQ(b.body, 2);
  EXPECT_EQ(b.left_wing, 3);
  EXPECT_EQ(b.first_node, 2);
  EXPECT_EQ(b.node_end, 4);
  EXPECT_EQ(node_end_of(merged, a), 2);
  EXPECT_EQ(node_end_of(merged, ModelBinding{}), 4);  // -1: to the end
}

}  // namespace
}  // namespace papilio::scene
