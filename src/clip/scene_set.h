#pragma once
// The scene's [set] (docs/set.md): the artist's geometry, read through the
// model reader (io/model, every check of a [model] file), kept to its
// `nodes`, placed by scale, yaw and offset, and made solid with the ground
// (world/solid_world.h).

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/scene/scene_config.h"
#include "scene/draw_list.h"
#include "scene/model.h"
#include "world/solid_world.h"

namespace papilio::clip {

// At most this many triangles in a set: a garden of 1 M is a real one, and
// 5 M keep Embree's BVH and the draw within a few hundred MB.
inline constexpr std::size_t kMaxSetTriangles = 5'000'000;

// Texture sides in a set: an 8K texture is a hero asset's; past it the GL
// upload alone would be a quarter of the memory budget.
inline constexpr int kMaxSetTexturePx = 8192;

// One kept mesh where the set places it: what a frame draws.
struct SetPiece {
  int mesh = 0;  // into SceneSet::model.meshes
  glm::mat4 model_to_world{1.0f};
  int node = 0;  // into SceneSet::node_names
};

struct SceneSet {
  std::filesystem::path file;
  scene::Model model;  // the kept pieces' meshes, materials and textures alone (no nodes)
  std::vector<world::SolidMesh> solids;  // each kept mesh, placed in the world
  std::vector<SetPiece> pieces;          // the same meshes, to draw
  std::vector<std::string> node_names;   // the kept nodes' names, each once: the mattes
  std::size_t triangles = 0;
  glm::dvec3 min_m{0.0}, max_m{0.0};  // the placed vertices' bounds (none: both 0)
};

// The set file a scene names, resolved against the scene's folder; empty without one.
std::filesystem::path set_path(const io::SceneConfig& scene);

// Reads and places the scene's set. InputError naming the file for a file the
// model reader refuses, a `nodes` name it lacks (with the names it has), or
// more than kMaxSetTriangles.
SceneSet load_scene_set(const io::SceneConfig& scene);

// The set's pieces as draw items (part = set), their meshes numbered from
// `first_mesh`: where the set's model follows the cast's in the renderer's.
std::vector<scene::DrawItem> set_draw_items(const SceneSet& set, int first_mesh);

// The GL memory the set's meshes and mipmapped textures take once uploaded, in bytes.
double set_gl_bytes(const SceneSet& set);

// The solid world of a scene: its set (loaded now when `set` is null and the
// scene names one) and the ground at environment.ground_height_m.
std::shared_ptr<const world::SolidWorld> scene_world(const io::SceneConfig& scene,
                                                     const SceneSet* set = nullptr);

}  // namespace papilio::clip
