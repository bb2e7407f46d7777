#include "io/model/node_animation.h"

#include <algorithm>

#include <glm/gtc/quaternion.hpp>

namespace papilio::io::detail {
namespace {

// Keyed value at time t of a channel's keys (LINEAR, held outside the keys).
// A binary search: a guide has up to a million keys, each looked up once.
template <typename Key, typename Mix>
auto sample(const Key* keys, unsigned count, double t, Mix mix) {
  if (t <= keys[0].mTime) return keys[0].mValue;
  const Key* end = keys + count;
  const Key* after =
      std::lower_bound(keys, end, t, [](const Key& k, double time) { return k.mTime < time; });
  if (after == end) return keys[count - 1].mValue;
  const Key& before = *(after - 1);
  const double span = after->mTime - before.mTime;
  const double f = span > 0 ? (t - before.mTime) / span : 1.0;
  return mix(before.mValue, after->mValue, static_cast<float>(f));
}

glm::dmat4 to_glm(const aiMatrix4x4& m) {
  glm::dmat4 out;
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col)
      out[col][row] = m[static_cast<unsigned>(row)][static_cast<unsigned>(col)];
  return out;
}

// A node's local transform at tick t: its channel's keys where it has them,
// else its rest transform's part.
glm::dmat4 local_at(const aiNode& node, const aiNodeAnim* channel, double t) {
  if (channel == nullptr) return to_glm(node.mTransformation);
  aiVector3D rest_scale, rest_position;
  aiQuaternion rest_rotation;
  node.mTransformation.Decompose(rest_scale, rest_rotation, rest_position);
  const auto lerp = [](const aiVector3D& a, const aiVector3D& b, float f) {
    return a + (b - a) * f;
  };
  const auto slerp = [](const aiQuaternion& a, const aiQuaternion& b, float f) {
    aiQuaternion out;
    aiQuaternion::Interpolate(out, a, b, f);
    return out;
  };
  const aiVector3D p = channel->mNumPositionKeys
                           ? sample(channel->mPositionKeys, channel->mNumPositionKeys, t, lerp)
                           : rest_position;
  const aiQuaternion q = channel->mNumRotationKeys
                             ? sample(channel->mRotationKeys, channel->mNumRotationKeys, t, slerp)
                             : rest_rotation;
  const aiVector3D s = channel->mNumScalingKeys
                           ? sample(channel->mScalingKeys, channel->mNumScalingKeys, t, lerp)
                           : rest_scale;
  const glm::dquat rotation(q.w, q.x, q.y, q.z);
  glm::dmat4 m = glm::mat4_cast(glm::normalize(rotation));
  m[0] *= s.x;
  m[1] *= s.y;
  m[2] *= s.z;
  m[3] = glm::dvec4(p.x, p.y, p.z, 1.0);
  return m;
}

}  // namespace

const aiNodeAnim* channel_of(const aiAnimation& animation, const aiNode& node) {
  for (unsigned c = 0; c < animation.mNumChannels; ++c)
    if (animation.mChannels[c]->mNodeName == node.mName) return animation.mChannels[c];
  return nullptr;
}

glm::dmat4 node_world_at(const aiNode& node, const aiAnimation* animation, double tick) {
  glm::dmat4 world(1.0);
  for (const aiNode* n = &node; n != nullptr; n = n->mParent)
    world = local_at(*n, animation ? channel_of(*animation, *n) : nullptr, tick) * world;
  return world;
}

}  // namespace papilio::io::detail
