#pragma once
// Internal to io/: where an animated node of an assimp scene is at a time,
// for what papilio reads back from DCC files (guides, cameras). LINEAR between
// keys, as glTF samples them, held outside them.

#include <assimp/anim.h>
#include <assimp/scene.h>
#include <glm/glm.hpp>

namespace papilio::io::detail {

// The channel animating `node` in `animation`, or nullptr.
const aiNodeAnim* channel_of(const aiAnimation& animation, const aiNode& node);

// The node's world transform at `tick` (in the animation's ticks): its own
// channel and every animated ancestor's evaluated there, rest transforms elsewhere.
glm::dmat4 node_world_at(const aiNode& node, const aiAnimation* animation, double tick);

}  // namespace papilio::io::detail
