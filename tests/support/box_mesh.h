#pragma once
// An axis-aligned box as a closed mesh of 12 outward triangles, and the
// distance to it worked out by hand: the world tests' independent measure.

#include <string>

#include <glm/glm.hpp>

#include "world/solid_world.h"

namespace papilio::test {

inline world::SolidMesh box_mesh(const std::string& name, glm::dvec3 lo, glm::dvec3 hi) {
  world::SolidMesh m;
  m.name = name;
  for (int k = 0; k < 8; ++k)
    m.positions_m.push_back(
        glm::vec3(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z));
  m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
               2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return m;
}

// From outside the box; 0 inside.
inline double box_distance(glm::dvec3 p, glm::dvec3 lo, glm::dvec3 hi) {
  return glm::length(glm::max(glm::max(lo - p, p - hi), glm::dvec3(0.0)));
}

}  // namespace papilio::test
