#include "io/model/node_animation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "base/input_error.h"

namespace papilio::io::detail {
namespace {

// Keyed value at time t of a channel's keys (LINEAR, held outside the keys).
// A binary search: a guide has up to a million keys, each looked up once.
// Safe for NaN times and NaN key times (a hostile file's): every comparison
// with NaN is false, so a NaN t or a NaN first key answers the first key, and
// the search never steps outside [keys + 1, keys + count].
template <typename Key, typename Mix>
auto sample(const Key* keys, unsigned count, double t, Mix mix) {
  if (!(t > keys[0].mTime)) return keys[0].mValue;
  unsigned low = 1, high = count;  // the first key at or after t lies in [low, high]
  while (low < high) {
    const unsigned middle = low + (high - low) / 2;
    if (keys[middle].mTime < t)
      low = middle + 1;
    else
      high = middle;
  }
  if (low == count) return keys[count - 1].mValue;
  const Key& before = keys[low - 1];
  const Key& after = keys[low];
  const double span = after.mTime - before.mTime;
  const double f = span > 0 ? (t - before.mTime) / span : 1.0;
  return mix(before.mValue, after.mValue, static_cast<float>(std::clamp(f, 0.0, 1.0)));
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

// Key times finite and ascending; `what` names the keys in messages.
template <typename Key>
void check_times(const Key* keys, unsigned count, const std::string& where, const char* what) {
  for (unsigned i = 0; i < count; ++i) {
    const double t = keys[i].mTime;
    if (!std::isfinite(t))
      throw InputError(where + " " + what + " key " + std::to_string(i + 1) +
                       ": its time is not a finite number; key times must be finite and ascending");
    if (i > 0 && t < keys[i - 1].mTime)
      throw InputError(where + " " + what + " key " + std::to_string(i + 1) + ": its time " +
                       std::to_string(t) + " comes before the previous key's " +
                       std::to_string(keys[i - 1].mTime) + "; key times must be ascending");
  }
}

void check_channel(const aiNodeAnim& channel, const std::string& where) {
  check_times(channel.mPositionKeys, channel.mNumPositionKeys, where, "translation");
  check_times(channel.mRotationKeys, channel.mNumRotationKeys, where, "rotation");
  check_times(channel.mScalingKeys, channel.mNumScalingKeys, where, "scale");
  for (unsigned i = 0; i < channel.mNumRotationKeys; ++i) {
    const aiQuaternion& q = channel.mRotationKeys[i].mValue;
    const double norm =
        std::sqrt(double(q.w) * q.w + double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
    // glm would normalize a zero quaternion to the identity without a word.
    if (!(norm > 1e-6) || !std::isfinite(norm))
      throw InputError(where + " rotation key " + std::to_string(i + 1) + ": its quaternion (" +
                       std::to_string(q.x) + ", " + std::to_string(q.y) + ", " +
                       std::to_string(q.z) + ", " + std::to_string(q.w) +
                       ") is not a rotation; a rotation key is a non-zero, finite quaternion");
  }
}

}  // namespace

void check_node_keys(const aiAnimation& animation, const aiNode& node, const std::string& file) {
  for (const aiNode* n = &node; n != nullptr; n = n->mParent)
    if (const aiNodeAnim* channel = channel_of(animation, *n))
      check_channel(*channel, file + " node '" + n->mName.C_Str() + "'");
}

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
