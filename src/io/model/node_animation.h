#pragma once
// Internal to io/: where an animated node of an assimp scene is at a time,
// for what papilio reads back from DCC files (guides, cameras). LINEAR between
// keys, as glTF samples them, held outside them. Sampling is memory-safe
// for any key times (NaN included); check_node_keys says which are sound.

#include <string>

#include <assimp/anim.h>
#include <assimp/scene.h>
#include <glm/glm.hpp>

namespace papilio::io::detail {

// The channel animating `node` in `animation`, or nullptr.
const aiNodeAnim* channel_of(const aiAnimation& animation, const aiNode& node);

// InputError "<file> node 'N' rotation key K: ..." unless every key of the
// channels that move `node` in `animation` (its own and its ancestors') has a
// finite time, ascending within its channel, and every rotation key is a
// finite, non-zero quaternion. Call it where a file is read, before sampling.
void check_node_keys(const aiAnimation& animation, const aiNode& node, const std::string& file);

// The node's world transform at `tick` (in the animation's ticks): its own
// channel and every animated ancestor's evaluated there, rest transforms elsewhere.
glm::dmat4 node_world_at(const aiNode& node, const aiAnimation* animation, double tick);

}  // namespace papilio::io::detail
