#pragma once
// Where each node of the model sits for a pose:
// the whole model rides with the body, pitched nose-up by φ about the body
// node's origin; the left wing turns by +θ and the right by -θ about their
// local +Z (the body's long axis), pivoting at their node origins (the hinges).

#include <vector>

#include <glm/glm.hpp>

#include "anim/track.h"
#include "scene/model.h"

namespace papilio::scene {

// World transform of every node (index as in Model::nodes).
std::vector<glm::mat4> node_world_transforms(const Model& model, const ModelBinding& binding,
                                             const anim::Pose& pose);

// Rest-pose world transforms (no animation).
std::vector<glm::mat4> rest_world_transforms(const Model& model);

// Rest-pose world transform of one node (its parents applied in the same
// order as above, so the two agree to the bit); identity for -1.
glm::dmat4 rest_world_transform(const Model& model, int node);

// The body's rigid motion: body origin to pose.body_position_m, pitch φ nose-up.
glm::dmat4 body_motion(const Model& model, const ModelBinding& binding, const anim::Pose& pose);

}  // namespace papilio::scene
