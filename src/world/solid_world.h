#pragma once
// The solid world (issue "A world to fly in"): the artist's set, as placed
// triangles, and the ground plane, asked how far a point is from the nearest
// surface and whether it lies inside. Embree builds and walks the BVH; the
// ground is exact, a plane.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace papilio::world {

// One mesh of the set in world space (metres; MODEL.md's axes: x left, y up, z forward).
struct SolidMesh {
  std::string name;  // its node's, for messages and mattes
  std::vector<glm::vec3> positions_m;
  std::vector<std::uint32_t> indices;  // triangles, three a face
};

struct NearestSurface {
  double distance_m = std::numeric_limits<double>::infinity();
  glm::dvec3 point_m{0.0};  // on the surface
  std::string name;         // the mesh's, or "ground"; empty: nothing within reach
};

class SolidWorld {
 public:
  // InputError for an index out of range; EnvironmentError when Embree fails (memory).
  SolidWorld(std::vector<SolidMesh> meshes, double ground_height_m);
  ~SolidWorld();
  SolidWorld(const SolidWorld&) = delete;
  SolidWorld& operator=(const SolidWorld&) = delete;

  // The closest surface point, the ground's included, within `within_m`.
  NearestSurface nearest(const glm::dvec3& p, double within_m = 1e30) const;

  // Below the ground, or inside a closed node: every ray out of it, both ways
  // along three skew axes, crosses that node's meshes (those of one name) an
  // odd number of times (so an open sheet, a leaf or a fence board, has no
  // inside).
  bool inside(const glm::dvec3& p) const;
  // The mesh `p` is inside ("ground" below it); empty when free.
  std::string inside_of(const glm::dvec3& p) const;

  // How far straight up from `p` the first of the set's surfaces lies, within
  // `up_to_m` (the ground is not counted); none when nothing is there.
  std::optional<double> set_above_m(const glm::dvec3& p, double up_to_m) const;

  double ground_height_m() const { return ground_height_m_; }
  std::size_t triangle_count() const { return triangles_; }
  const std::vector<SolidMesh>& meshes() const { return meshes_; }

 private:
  struct Embree;
  std::vector<SolidMesh> meshes_;
  std::vector<std::string> node_names_;    // each name once, in the meshes' order
  std::vector<std::size_t> node_of_mesh_;  // index into node_names_ of mesh k
  double ground_height_m_ = 0;
  std::size_t triangles_ = 0;
  std::unique_ptr<Embree> embree_;
};

}  // namespace papilio::world
