#include "io/model/node_animation.h"

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "support/input_error_of.h"

namespace papilio::io::detail {
namespace {

using papilio::testing::input_error_of;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A root with one child "cam"; the animation moves the child along x.
struct Rig {
  aiNode root{"root"};
  aiNode* cam = new aiNode("cam");  // owned by root
  aiAnimation animation;

  explicit Rig(std::initializer_list<std::pair<double, float>> x_keys) {
    root.mNumChildren = 1;
    root.mChildren = new aiNode* [1] { cam };
    cam->mParent = &root;
    animation.mNumChannels = 1;
    animation.mChannels = new aiNodeAnim* [1] { channel("cam") };
    aiNodeAnim& c = *animation.mChannels[0];
    c.mNumPositionKeys = static_cast<unsigned>(x_keys.size());
    c.mPositionKeys = new aiVectorKey[x_keys.size()];
    unsigned i = 0;
    for (const auto& [t, x] : x_keys) c.mPositionKeys[i++] = aiVectorKey(t, aiVector3D(x, 0, 0));
  }
  static aiNodeAnim* channel(const char* node) {
    auto* c = new aiNodeAnim;
    c->mNodeName = node;
    return c;
  }
  double x_at(double tick) const { return node_world_at(*cam, &animation, tick)[3][0]; }
};

TEST(NodeAnimation, SamplesBetweenKeysAndHoldsOutsideThem) {
  const Rig rig({{0.0, 1.0f}, {1.0, 3.0f}, {2.0, 7.0f}});
  EXPECT_DOUBLE_EQ(rig.x_at(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(rig.x_at(0.5), 2.0);
  EXPECT_DOUBLE_EQ(rig.x_at(1.5), 5.0);
  EXPECT_DOUBLE_EQ(rig.x_at(9.0), 7.0);
}

TEST(NodeAnimation, ANanTimeAnswersTheFirstKeyWithoutReadingBeforeIt) {
  // Issue 22: a NaN time made the search read keys[-1] (ASan: out of bounds).
  const Rig rig({{0.0, 1.0f}, {1.0, 3.0f}});
  EXPECT_DOUBLE_EQ(rig.x_at(kNaN), 1.0);
}

TEST(NodeAnimation, NanKeyTimesStayWithinTheKeys) {
  const Rig first_nan({{kNaN, 1.0f}, {1.0, 3.0f}});
  EXPECT_DOUBLE_EQ(first_nan.x_at(0.5), 1.0);
  const Rig middle_nan({{0.0, 1.0f}, {kNaN, 3.0f}, {2.0, 7.0f}});
  for (const double t : {0.5, 1.0, 1.5, 3.0}) {
    const double x = middle_nan.x_at(t);
    EXPECT_TRUE(x >= 1.0 && x <= 7.0) << t << ": " << x;  // some key's value or between two
  }
}

TEST(NodeAnimation, KeyChecksNameTheFileNodeAndKey) {
  EXPECT_EQ(input_error_of([] {
              const Rig rig({{0.0, 1.0f}, {1.0, 3.0f}});
              check_node_keys(rig.animation, *rig.cam, "shot.glb");
            }),
            "no InputError");
  EXPECT_EQ(input_error_of([] {
              const Rig rig({{0.0, 1.0f}, {kNaN, 3.0f}});
              check_node_keys(rig.animation, *rig.cam, "shot.glb");
            }),
            "shot.glb node 'cam' translation key 2: its time is not a finite number; key times "
            "must be finite and ascending");
  EXPECT_NE(input_error_of([] {
              const Rig rig({{0.0, 1.0f}, {2.0, 3.0f}, {1.0, 3.0f}});
              check_node_keys(rig.animation, *rig.cam, "shot.glb");
            }).find("shot.glb node 'cam' translation key 3: its time 1.000000 comes before"),
            std::string::npos);
}

TEST(NodeAnimation, AZeroRotationIsRefusedOnTheNodeAndOnItsAncestors) {
  // glm normalises a zero quaternion to the identity without a word: the camera looked at the sky.
  const auto with_rotation = [](const char* node, float w) {
    Rig rig({{0.0, 1.0f}});
    aiNodeAnim* rotated = rig.animation.mChannels[0];  // the camera's own channel, or the root's
    if (std::string(node) != "cam") {
      rotated = Rig::channel(node);
      aiNodeAnim** channels = new aiNodeAnim* [2] { rig.animation.mChannels[0], rotated };
      delete[] rig.animation.mChannels;
      rig.animation.mChannels = channels;
      rig.animation.mNumChannels = 2;
    }
    rotated->mNumRotationKeys = 2;
    rotated->mRotationKeys = new aiQuatKey[2]{aiQuatKey(0.0, aiQuaternion(1, 0, 0, 0)),
                                              aiQuatKey(1.0, aiQuaternion(w, 0, 0, 0))};
    return input_error_of([&] { check_node_keys(rig.animation, *rig.cam, "shot.glb"); });
  };
  EXPECT_EQ(with_rotation("cam", 1.0f), "no InputError");
  EXPECT_NE(with_rotation("cam", 0.0f)
                .find("shot.glb node 'cam' rotation key 2: its quaternion (0.000000, 0.000000, "
                      "0.000000, 0.000000) is not a rotation"),
            std::string::npos);
  EXPECT_NE(with_rotation("root", 0.0f).find("shot.glb node 'root' rotation key 2"),
            std::string::npos);
  EXPECT_NE(with_rotation("cam", std::numeric_limits<float>::infinity()).find("not a rotation"),
            std::string::npos);
}

}  // namespace
}  // namespace papilio::io::detail
