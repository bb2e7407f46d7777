#pragma once
// The point of a triangle closest to a point: the per-primitive step of
// Embree's closest-point query (solid_world.cpp). Ericson, Real-Time
// Collision Detection, 5.1.5: the Voronoi regions of the vertices, then of
// the edges, else the face.

#include <glm/glm.hpp>

namespace papilio::world {

glm::dvec3 closest_point_on_triangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b,
                                     const glm::dvec3& c);

}  // namespace papilio::world
