#include "io/model/model_binding.h"

#include <string>

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "io/model/model_import.h"
#include "support/model_test_util.h"

namespace papilio::io {
namespace {

TEST(ModelBinding, FindsTheButterflyNodes) {
  const scene::Model model = load_model(test::butterfly_asset());
  const scene::ModelBinding binding =
      bind_model_nodes(model, "body", "wing_left", "wing_right", "butterfly.glb");
  EXPECT_EQ(model.nodes[binding.body].name, "body");
  EXPECT_EQ(model.nodes[binding.left_wing].name, "wing_left");
  EXPECT_EQ(model.nodes[binding.right_wing].name, "wing_right");
}

TEST(ModelBinding, MissingNodeListsTheNodes) {
  scene::Model model;
  model.nodes.resize(3);
  model.nodes[0].name = "root";
  model.nodes[1].name = "torso";
  model.nodes[1].parent = 0;
  model.nodes[2].name = "wing_left";
  model.nodes[2].parent = 1;
  try {
    bind_model_nodes(model, "torso", "wing_left", "wing_R", "bug.glb");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("model bug.glb has no node 'wing_R'"), std::string::npos) << message;
    EXPECT_NE(message.find("[model] key"), std::string::npos) << message;
    EXPECT_NE(message.find("its nodes are: root, torso, wing_left"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace papilio::io
