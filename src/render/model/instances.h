#pragma once
// Internal: the frame's items as instanced draws (a flock is one draw per mesh
// part, not one per butterfly). Each pass culls the items to its own view
// (the camera's, the sun's) and groups the rest by mesh, surface and winding;
// the groups' per-instance transforms and tints go into one buffer that the
// mesh's vertex array reads at locations 3..10 (mesh.vert, shadow.vert).

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "render/gl/gl_object.h"
#include "render/model/gpu_model.h"
#include "scene/draw_list.h"

namespace papilio::render::detail {

// One instanced draw: `count` instances from `first` in the buffer. A far
// group is a batch instead: its stand-ins placed in world space on the CPU,
// one plain draw of `index_count` indices from `first_index` (llvmpipe pays
// some 10 µs per instance of an instanced draw, however small the mesh:
// measured 22 ms of a 200-butterfly frame's lit pass against 8.5 ms for 20).
struct InstanceGroup {
  int mesh = 0;
  scene::Surface surface = scene::Surface::plain;
  bool set = false;       // the set's (scene::ModelPart::set), not a butterfly's
  bool mirrored = false;  // the transform reflects: front faces turn clockwise
  bool far = false;       // drawn as the mesh's far stand-in (GpuModel::far_mesh)
  bool batched = false;   // far, and in the frame's batch (bounded; else instanced)
  GLint first = 0;
  GLsizei count = 0;
  GLsizei first_index = 0, index_count = 0;  // a far group's batch
};

// Whether a box placed by `model_to_world` can reach `world_to_clip`'s view
// volume: false only when all 8 corners lie outside one clip plane.
bool box_in_view(const glm::vec3& min_m, const glm::vec3& max_m, const glm::mat4& model_to_world,
                 const glm::mat4& world_to_clip);

// The radius in pixels of a box's bounding sphere placed by `model_to_world`
// and seen through `world_to_clip` on a target `height_px` high; infinite
// where the sphere reaches the camera's plane.
float projected_radius_px(const glm::vec3& min_m, const glm::vec3& max_m,
                          const glm::mat4& model_to_world, const glm::mat4& world_to_clip,
                          int height_px);

// Which of a frame's items a pass draws.
enum class ItemFilter { all, set, cast };

class InstanceBuffer {
 public:
  InstanceBuffer();

  // The groups of `frame`'s non-empty items that `world_to_clip` may see, in
  // the order their first item comes, each group's items in theirs. In a
  // crowd (frame.far_stand_ins) an item whose mesh has a far stand-in is drawn
  // as it where the mesh's bounding sphere is under GpuMesh::far_radius_px
  // (kFarRadiusPx or less) on a target `height_px` high.
  // `filter` keeps the set's items, the cast's, or both.
  std::span<const InstanceGroup> fill(const GpuModel& model, const scene::FrameDrawList& frame,
                                      const glm::mat4& world_to_clip, int height_px,
                                      ItemFilter filter = ItemFilter::all);
  // The mesh a group draws, its far stand-in or itself.
  static const GpuMesh& mesh_of(const GpuModel& model, const InstanceGroup& group);
  // Points `mesh`'s vertex array at the group's instances (binds the array).
  void bind(const GpuMesh& mesh, const InstanceGroup& group) const;
  // Binds the batch's vertex array, the per-instance locations held at the
  // identity and the tint per vertex: for a far group's glDrawElements.
  void bind_batch() const;
  // The group's draw: instanced, or its batch.
  void draw(const GpuModel& model, const InstanceGroup& group) const;

 private:
  struct Instance {
    glm::mat4 model_to_world;
    glm::mat3 normal_to_world;
    glm::vec3 tint;
  };
  struct BatchVertex {
    glm::vec3 position_m;  // world
    glm::vec3 normal;      // world
    glm::vec2 uv;
    glm::vec3 tint;
  };
  void add_to_batch(const scene::Mesh& mesh, const scene::DrawItem& item);
  GlObject buffer_;
  std::size_t capacity_bytes_ = 0;
  GlObject batch_array_, batch_vertices_, batch_indices_;
  std::size_t batch_vertex_capacity_ = 0, batch_index_capacity_ = 0;
  std::vector<BatchVertex> batch_vertex_data_;
  std::vector<std::uint32_t> batch_index_data_;
  std::vector<Instance> instances_;
  std::vector<InstanceGroup> groups_;
  std::vector<int> group_of_item_;
};

}  // namespace papilio::render::detail
