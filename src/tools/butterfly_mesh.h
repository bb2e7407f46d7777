#pragma once
// Mesh builders for the procedural butterfly: lofted tubes for the body
// parts and a flat, alpha-cut grid for each wing.

#include <vector>

#include <glm/glm.hpp>

#include "scene/model.h"

namespace papilio::tools {

// One cross-section of a tube: an ellipse around `centre`, in the plane
// normal to the path, with half-axes `radius_side_m` (horizontal) and
// `radius_up_m` (toward +Y as far as the path allows).
struct TubeSection {
  glm::vec3 centre{0.0f};
  float radius_side_m = 0.0f;
  float radius_up_m = 0.0f;
};

// Closed tube through the sections (at least 2), capped by a pole vertex at
// each end; smooth normals. `segments` vertices per ring.
scene::Mesh make_tube(const std::string& name, const std::vector<TubeSection>& sections,
                      int segments, int material);

// Ellipsoid along Z centred at the origin, as a tube of `rings` sections.
scene::Mesh make_ellipsoid(const std::string& name, glm::vec3 radii_m, int rings, int segments,
                           int material);

// Flat wing in the y = 0 plane of its node: x = side * span (side = +1 for the
// left wing, -1 for the right), z forward. A grid of cells_x x cells_z over
// the texture rectangle keeps only the cells that hold part of the outline,
// so the triangles hug the wing while the texture's alpha gives its exact
// edge. Normals are +Y; winding is counter-clockwise seen from +Y.
scene::Mesh make_wing(const std::string& name, float wing_length_m, float side, int cells_x,
                      int cells_z, int material);

}  // namespace papilio::tools
