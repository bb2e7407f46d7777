#include "clip/scene_set.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "base/input_error.h"
#include "base/number_text.h"
#include "io/model/model_import.h"
#include "physics/params.h"
#include "scene/pose_transforms.h"

namespace papilio::clip {
namespace {

// As the scene's own coordinates (io/scene/scene_keys.cpp): exact in float.
constexpr double kMaxSetCoordinateM = 1e5;

std::string vector_text(const glm::dvec3& p) {
  std::string t(1, '[');  // appended: GCC 12 -O3 warns falsely on "[" + a string
  t += message_number(p.x);
  t += ", ";
  t += message_number(p.y);
  t += ", ";
  t += message_number(p.z);
  return t += ']';
}

// Node indices to keep: every node, or the named ones and all below them.
std::vector<bool> kept_nodes(const scene::Model& model, const io::SetConfig& set,
                             const std::filesystem::path& file) {
  std::vector<bool> keep(model.nodes.size(), set.nodes.empty());
  for (const std::string& name : set.nodes) {
    // Every node of that name: files often repeat one ("fence", "Cube").
    std::vector<int> roots;
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
      if (model.nodes[n].name == name) roots.push_back(static_cast<int>(n));
    if (roots.empty()) {
      std::string names;
      for (std::size_t k = 0; k < model.nodes.size() && k < 20; ++k)
        names += (k ? ", " : "") + ("'" + model.nodes[k].name + "'");
      if (model.nodes.size() > 20) names += ", ...";
      throw InputError(file.string() + ": set.nodes names '" + name +
                       "', which the file does not have (its nodes: " + names + ")");
    }
    for (std::size_t n = 0; n < model.nodes.size(); ++n)
      for (int root : roots)
        if (scene::is_under(model, static_cast<int>(n), root)) keep[n] = true;
  }
  return keep;
}

// Scale, then yaw about +y, then offset (the [set] keys).
glm::dmat4 placement(const io::SetConfig& set) {
  const double yaw = physics::deg_to_rad(set.yaw_deg);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(std::cos(yaw), 0, -std::sin(yaw), 0) * set.scale;
  m[1] = glm::dvec4(0, 1, 0, 0) * set.scale;
  m[2] = glm::dvec4(std::sin(yaw), 0, std::cos(yaw), 0) * set.scale;
  m[3] = glm::dvec4(set.offset_m, 1.0);
  return m;
}

// The model cut to the pieces' meshes, their materials and textures: what
// is drawn, uploaded and counted. A kept texture past kMaxSetTexturePx is
// InputError naming the file and the material.
void keep_only_pieces(SceneSet& s) {
  scene::Model kept;
  std::vector<int> mesh_to(s.model.meshes.size(), -1);
  std::vector<int> material_to(s.model.materials.size(), -1);
  std::vector<int> texture_to(s.model.textures.size(), -1);
  // Each keeps its source once and answers its index in `kept`.
  auto keep_texture = [&](int t, const std::string& material) {
    int& to = texture_to[static_cast<std::size_t>(t)];
    if (to >= 0) return to;
    Image& image = s.model.textures[static_cast<std::size_t>(t)];
    if (image.width > kMaxSetTexturePx || image.height > kMaxSetTexturePx)
      throw InputError(s.file.string() + ": material '" + material + "' has a texture of " +
                       std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " px; a set's textures have at most " + std::to_string(kMaxSetTexturePx) +
                       " px a side");
    to = static_cast<int>(kept.textures.size());
    kept.textures.push_back(std::move(image));
    return to;
  };
  auto keep_material = [&](int m) {
    int& to = material_to[static_cast<std::size_t>(m)];
    if (to >= 0) return to;
    scene::Material material = s.model.materials[static_cast<std::size_t>(m)];
    if (material.texture >= 0) material.texture = keep_texture(material.texture, material.name);
    to = static_cast<int>(kept.materials.size());
    kept.materials.push_back(std::move(material));
    return to;
  };
  auto keep_mesh = [&](int m) {
    int& to = mesh_to[static_cast<std::size_t>(m)];
    if (to >= 0) return to;
    scene::Mesh mesh = std::move(s.model.meshes[static_cast<std::size_t>(m)]);
    mesh.material = keep_material(mesh.material);
    to = static_cast<int>(kept.meshes.size());
    kept.meshes.push_back(std::move(mesh));
    return to;
  };
  for (SetPiece& piece : s.pieces) piece.mesh = keep_mesh(piece.mesh);
  s.model = std::move(kept);
}

}  // namespace

std::filesystem::path set_path(const io::SceneConfig& scene) {
  if (scene.set.file.empty()) return {};
  return io::beside_scene(scene, scene.set.file);
}

SceneSet load_scene_set(const io::SceneConfig& scene) {
  SceneSet s;
  s.file = set_path(scene);
  if (s.file.empty()) return s;
  s.model = io::load_model(s.file);
  const std::vector<bool> keep = kept_nodes(s.model, scene.set, s.file);
  const std::vector<glm::mat4> world = scene::rest_world_transforms(s.model);
  const glm::dmat4 place = placement(scene.set);
  std::unordered_map<std::string, int> node_of_name;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (std::size_t n = 0; n < s.model.nodes.size(); ++n) {
    if (!keep[n]) continue;
    const glm::dmat4 to_world = place * glm::dmat4(world[n]);
    if (s.model.nodes[n].meshes.empty()) continue;
    const std::string& name = s.model.nodes[n].name;
    const auto [named, added] =
        node_of_name.try_emplace(name, static_cast<int>(s.node_names.size()));
    if (added) s.node_names.push_back(name);
    const int node = named->second;
    for (int mesh_index : s.model.nodes[n].meshes) {
      s.pieces.push_back({mesh_index, glm::mat4(to_world), node});
      const scene::Mesh& mesh = s.model.meshes[static_cast<std::size_t>(mesh_index)];
      s.triangles += mesh.indices.size() / 3;
      if (s.triangles > kMaxSetTriangles)
        throw InputError(s.file.string() + ": more than " + message_number(kMaxSetTriangles) +
                         " triangles in the set's kept nodes; a set has at most that many "
                         "(keep fewer with set.nodes, or decimate it)");
      world::SolidMesh solid;
      solid.name = s.model.nodes[n].name;
      solid.positions_m.reserve(mesh.vertices.size());
      for (const scene::Vertex& v : mesh.vertices) {
        const glm::dvec3 p(to_world * glm::dvec4(glm::dvec3(v.position), 1));
        // Embree builds its BVH in float: a NaN or a far vertex would break it.
        if (!(glm::all(glm::lessThanEqual(glm::abs(p), glm::dvec3(kMaxSetCoordinateM)))))
          throw InputError(s.file.string() + ": node '" + solid.name + "' has a vertex at " +
                           vector_text(p) + " m once placed; a set lies within +-" +
                           message_number(kMaxSetCoordinateM) + " m of the origin");
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        solid.positions_m.emplace_back(p);
      }
      solid.indices = mesh.indices;
      s.solids.push_back(std::move(solid));
    }
  }
  if (lo.x <= hi.x) {
    s.min_m = lo;
    s.max_m = hi;
  }
  keep_only_pieces(s);
  return s;
}

std::vector<scene::DrawItem> set_draw_items(const SceneSet& set, int first_mesh) {
  std::vector<scene::DrawItem> items;
  items.reserve(set.pieces.size());
  for (const SetPiece& piece : set.pieces) {
    scene::DrawItem item;
    item.mesh = first_mesh + piece.mesh;
    item.model_to_world = piece.model_to_world;
    item.part = scene::ModelPart::set;
    item.set_node = piece.node;
    items.push_back(item);
  }
  return items;
}

double set_gl_bytes(const SceneSet& set) {
  double bytes = 0;
  for (const scene::Mesh& mesh : set.model.meshes)
    bytes += static_cast<double>(mesh.vertices.size()) * sizeof(scene::Vertex) +
             static_cast<double>(mesh.indices.size()) * sizeof(std::uint32_t);
  // sRGB RGBA8 with its mip chain (a third more).
  for (const Image& texture : set.model.textures)
    bytes += 4.0 / 3.0 * 4.0 * texture.width * static_cast<double>(texture.height);
  return bytes;
}

std::shared_ptr<const world::SolidWorld> scene_world(const io::SceneConfig& scene,
                                                     const SceneSet* set) {
  const double ground_m = scene.frame.environment.ground_height_m;
  if (set) return std::make_shared<const world::SolidWorld>(set->solids, ground_m);
  if (scene.set.file.empty())
    return std::make_shared<const world::SolidWorld>(std::vector<world::SolidMesh>{}, ground_m);
  return std::make_shared<const world::SolidWorld>(load_scene_set(scene).solids, ground_m);
}

}  // namespace papilio::clip
