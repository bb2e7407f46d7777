#include "scene/pose_transforms.h"

#include <algorithm>
#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>

namespace papilio::scene {
namespace {

// Parents come before children in assimp's and our own order, but do not rely
// on it: resolve each node recursively with memoisation.
// Nodes [first, end) (a butterfly's own in a merged model: their parents are
// among them); the others stay the identity.
std::vector<glm::dmat4> evaluate(const Model& model, const std::vector<glm::dmat4>& local,
                                 std::size_t first = 0, std::size_t end = SIZE_MAX) {
  end = std::min(end, model.nodes.size());
  std::vector<glm::dmat4> world(model.nodes.size(), glm::dmat4(1.0));
  std::vector<bool> done(model.nodes.size(), false);
  auto resolve = [&](auto&& self, std::size_t i) -> const glm::dmat4& {
    if (!done[i]) {
      const int parent = model.nodes[i].parent;
      world[i] = parent < 0 ? local[i] : self(self, static_cast<std::size_t>(parent)) * local[i];
      done[i] = true;
    }
    return world[i];
  };
  for (std::size_t i = first; i < end; ++i) resolve(resolve, i);
  return world;
}

std::vector<glm::dmat4> rest_locals(const Model& model, std::size_t first = 0,
                                    std::size_t end = SIZE_MAX) {
  end = std::min(end, model.nodes.size());
  std::vector<glm::dmat4> local(model.nodes.size(), glm::dmat4(1.0));
  for (std::size_t i = first; i < end; ++i) local[i] = glm::dmat4(model.nodes[i].local_transform);
  return local;
}

}  // namespace

std::vector<glm::mat4> rest_world_transforms(const Model& model) {
  std::vector<glm::mat4> out;
  for (const glm::dmat4& m : evaluate(model, rest_locals(model))) out.emplace_back(m);
  return out;
}

glm::dmat4 rest_world_transform(const Model& model, int node) {
  if (node < 0) return glm::dmat4(1.0);
  std::vector<int> chain;  // node, its parent, ..., the root
  for (int n = node; n >= 0; n = model.nodes[static_cast<std::size_t>(n)].parent)
    chain.push_back(n);
  glm::dmat4 world(model.nodes[static_cast<std::size_t>(chain.back())].local_transform);
  for (auto it = chain.rbegin() + 1; it != chain.rend(); ++it)
    world = world * glm::dmat4(model.nodes[static_cast<std::size_t>(*it)].local_transform);
  return world;
}

glm::dmat4 body_motion(const Model& model, const ModelBinding& binding, const anim::Pose& pose) {
  // Only the body's own chain: the whole hierarchy is not needed to place one node.
  const glm::dvec3 body_origin(rest_world_transform(model, binding.body)[3]);
  // Nose (+z) up (+y) is a rotation by -φ about +x (MODEL.md frame).
  const glm::dmat4 pitch = glm::rotate(glm::dmat4(1.0), -pose.body_pitch_rad, glm::dvec3(1, 0, 0));
  glm::dmat4 turn(1.0);
  // The 3D flight (docs/flight-model-3d.md): heading ψ about +y takes +z to (sin ψ, 0, cos ψ);
  // bank β > 0 rolls about the heading, left wing (+x) down. A planar flight skips both,
  // so its frames stay the same bytes.
  if (pose.body_heading_rad != 0.0 || pose.body_bank_rad != 0.0)
    turn = glm::rotate(glm::dmat4(1.0), pose.body_heading_rad, glm::dvec3(0, 1, 0)) *
           glm::rotate(glm::dmat4(1.0), -pose.body_bank_rad, glm::dvec3(0, 0, 1));
  return glm::translate(glm::dmat4(1.0), pose.body_position_m) * turn * pitch *
         glm::translate(glm::dmat4(1.0), -body_origin);
}

std::vector<glm::mat4> node_world_transforms(const Model& model, const ModelBinding& binding,
                                             const anim::Pose& pose) {
  const auto first = static_cast<std::size_t>(binding.first_node);
  const auto end = static_cast<std::size_t>(node_end_of(model, binding));
  std::vector<glm::dmat4> local = rest_locals(model, first, end);
  const glm::dvec3 long_axis(0, 0, 1);
  if (binding.left_wing >= 0)
    local[static_cast<std::size_t>(binding.left_wing)] *=
        glm::rotate(glm::dmat4(1.0), pose.wing_theta_rad, long_axis);
  if (binding.right_wing >= 0)
    local[static_cast<std::size_t>(binding.right_wing)] *=
        glm::rotate(glm::dmat4(1.0), -pose.wing_theta_rad, long_axis);
  const glm::dmat4 motion = body_motion(model, binding, pose);
  std::vector<glm::mat4> out;
  out.reserve(model.nodes.size());
  for (const glm::dmat4& w : evaluate(model, local, first, end)) out.emplace_back(motion * w);
  return out;
}

}  // namespace papilio::scene
