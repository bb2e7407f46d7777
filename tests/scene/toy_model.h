#pragma once
// A four-node model for scene tests: root -> body -> wing_left, wing_right.

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "scene/model.h"

namespace papilio::scene::testing {

// root -> body -> wing_left (hinge at x = +0.004), wing_right (x = -0.004).
inline Model toy_model() {
  Model m;
  m.nodes.push_back({"root", -1, glm::mat4(1.0f), {}});
  m.nodes.push_back({"body", 0, glm::mat4(1.0f), {0}});
  m.nodes.push_back({"wing_left", 1, glm::translate(glm::mat4(1.0f), {0.004f, 0, 0}), {1}});
  m.nodes.push_back({"wing_right", 1, glm::translate(glm::mat4(1.0f), {-0.004f, 0, 0}), {2}});
  m.meshes.resize(3);
  return m;
}
inline const ModelBinding kBinding{1, 2, 3};

inline glm::vec3 apply(const glm::mat4& m, glm::vec3 p) {
  return glm::vec3(m * glm::vec4(p, 1.0f));
}

}  // namespace papilio::scene::testing
