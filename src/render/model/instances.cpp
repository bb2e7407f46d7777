#include "render/model/instances.h"

#include <algorithm>
#include <cstddef>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>

#include "render/frame/frame_bounds.h"

namespace papilio::render::detail {
namespace {
// Vertex attribute locations of the per-instance data (mesh.vert, shadow.vert).
constexpr GLuint kModelToWorldLocation = 3;   // 4 columns: 3..6
constexpr GLuint kNormalToWorldLocation = 7;  // 3 columns: 7..9
constexpr GLuint kTintLocation = 10;
// A frame's batch: 4M vertices (176 MB) and 16M indices (64 MB) at most, well
// inside GLsizei; a crowd's far parts are a few dozen vertices each.
constexpr std::size_t kMaxBatchVertices = std::size_t{1} << 22;
constexpr std::size_t kMaxBatchIndices = std::size_t{1} << 24;
}  // namespace

bool box_in_view(const glm::vec3& min_m, const glm::vec3& max_m, const glm::mat4& model_to_world,
                 const glm::mat4& world_to_clip) {
  const glm::mat4 to_clip = world_to_clip * model_to_world;
  // Bit k of `outside` set while every corner so far is outside plane k.
  unsigned outside = 0x3f;
  for (const glm::vec4& corner : box_corners({min_m, max_m, model_to_world})) {
    const glm::vec4 c = to_clip * corner;
    unsigned bits = 0;
    bits |= c.x < -c.w ? 1u : 0u;
    bits |= c.x > c.w ? 2u : 0u;
    bits |= c.y < -c.w ? 4u : 0u;
    bits |= c.y > c.w ? 8u : 0u;
    bits |= c.z < -c.w ? 16u : 0u;
    bits |= c.z > c.w ? 32u : 0u;
    outside &= bits;
    if (outside == 0) return true;
  }
  return false;
}

float projected_radius_px(const glm::vec3& min_m, const glm::vec3& max_m,
                          const glm::mat4& model_to_world, const glm::mat4& world_to_clip,
                          int height_px) {
  const glm::mat3 linear(model_to_world);
  const float scale =
      std::max({glm::length(linear[0]), glm::length(linear[1]), glm::length(linear[2])});
  const float radius_m = 0.5f * glm::length(max_m - min_m) * scale;
  const glm::vec4 centre =
      world_to_clip * (model_to_world * glm::vec4(0.5f * (min_m + max_m), 1.0f));
  // Clip y per world metre across the view (P[1][1] for a camera, 1/half-height for the sun).
  const float y_per_m =
      glm::length(glm::vec3(world_to_clip[0][1], world_to_clip[1][1], world_to_clip[2][1]));
  if (!(centre.w > radius_m)) return std::numeric_limits<float>::infinity();
  return radius_m * y_per_m / centre.w * 0.5f * static_cast<float>(height_px);
}

InstanceBuffer::InstanceBuffer()
    : buffer_(GlKind::buffer),
      batch_array_(GlKind::vertex_array),
      batch_vertices_(GlKind::buffer),
      batch_indices_(GlKind::buffer) {
  glBindVertexArray(batch_array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, batch_vertices_.id());
  constexpr GLsizei stride = sizeof(BatchVertex);
  auto attribute = [](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset));
  };
  attribute(0, 3, offsetof(BatchVertex, position_m));
  attribute(1, 3, offsetof(BatchVertex, normal));
  attribute(2, 2, offsetof(BatchVertex, uv));
  attribute(kTintLocation, 3, offsetof(BatchVertex, tint));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, batch_indices_.id());
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void InstanceBuffer::add_to_batch(const scene::Mesh& mesh, const scene::DrawItem& item) {
  const auto base = static_cast<std::uint32_t>(batch_vertex_data_.size());
  const glm::mat3 normal_to_world = glm::inverseTranspose(glm::mat3(item.model_to_world));
  for (const scene::Vertex& v : mesh.vertices)
    batch_vertex_data_.push_back({glm::vec3(item.model_to_world * glm::vec4(v.position, 1.0f)),
                                  normal_to_world * v.normal, v.uv, item.tint});
  for (std::uint32_t index : mesh.indices) batch_index_data_.push_back(base + index);
}

const GpuMesh& InstanceBuffer::mesh_of(const GpuModel& model, const InstanceGroup& group) {
  const GpuMesh& mesh = model.mesh(group.mesh);
  return group.far ? model.far_mesh(mesh.far) : mesh;
}

std::span<const InstanceGroup> InstanceBuffer::fill(const GpuModel& model,
                                                    const scene::FrameDrawList& frame,
                                                    const glm::mat4& world_to_clip, int height_px,
                                                    ItemFilter filter) {
  groups_.clear();
  group_of_item_.assign(frame.items.size(), -1);
  // Pass 1: each visible item's group, and the groups' sizes.
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const scene::DrawItem& item = frame.items[i];
    const bool set = item.part == scene::ModelPart::set;
    if ((filter == ItemFilter::set && !set) || (filter == ItemFilter::cast && set)) continue;
    const GpuMesh& mesh = model.mesh(item.mesh);
    if (mesh.index_count == 0 ||
        !box_in_view(mesh.bounds_min_m, mesh.bounds_max_m, item.model_to_world, world_to_clip))
      continue;
    const bool mirrored = glm::determinant(glm::mat3(item.model_to_world)) < 0.0f;
    const bool far = frame.far_stand_ins && !set && mesh.far >= 0 &&
                     projected_radius_px(mesh.bounds_min_m, mesh.bounds_max_m, item.model_to_world,
                                         world_to_clip, height_px) < mesh.far_radius_px;
    int g = 0;
    const int groups = static_cast<int>(groups_.size());
    auto same = [&](const InstanceGroup& o) {
      return o.mesh == item.mesh && o.surface == item.surface && o.set == set &&
             o.mirrored == mirrored && o.far == far;
    };
    while (g < groups && !same(groups_[static_cast<std::size_t>(g)])) ++g;
    if (g == groups) groups_.push_back({item.mesh, item.surface, set, mirrored, far, false, 0, 0});
    ++groups_[static_cast<std::size_t>(g)].count;
    group_of_item_[i] = g;
  }
  // Pass 2: the instances, group after group.
  GLint first = 0;
  for (InstanceGroup& g : groups_) {
    g.first = first;
    first += g.count;
  }
  instances_.resize(static_cast<std::size_t>(first));
  std::vector<GLint> next(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) next[g] = groups_[g].first;
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    if (group_of_item_[i] < 0) continue;
    const scene::DrawItem& item = frame.items[i];
    instances_[static_cast<std::size_t>(next[static_cast<std::size_t>(group_of_item_[i])]++)] = {
        item.model_to_world, glm::inverseTranspose(glm::mat3(item.model_to_world)), item.tint};
  }
  upload_dynamic(buffer_, instances_.data(), instances_.size() * sizeof(Instance), capacity_bytes_);
  // Far groups: their stand-ins placed in world space, one batch each.
  batch_vertex_data_.clear();
  batch_index_data_.clear();
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    InstanceGroup& group = groups_[g];
    if (!group.far) continue;
    const scene::Mesh& source = model.far_source(model.mesh(group.mesh).far);
    // Past the batch's bound the group stays instanced (its stand-in is uploaded too).
    const std::size_t count = static_cast<std::size_t>(group.count);
    if (batch_vertex_data_.size() + count * source.vertices.size() > kMaxBatchVertices ||
        batch_index_data_.size() + count * source.indices.size() > kMaxBatchIndices)
      continue;
    group.batched = true;
    group.first_index = static_cast<GLsizei>(batch_index_data_.size());
    for (std::size_t i = 0; i < frame.items.size(); ++i)
      if (group_of_item_[i] == static_cast<int>(g)) add_to_batch(source, frame.items[i]);
    group.index_count = static_cast<GLsizei>(batch_index_data_.size()) - group.first_index;
  }
  if (!batch_index_data_.empty()) {
    glBindVertexArray(0);
    upload_dynamic(batch_vertices_, batch_vertex_data_.data(),
                   batch_vertex_data_.size() * sizeof(BatchVertex), batch_vertex_capacity_);
    upload_dynamic(batch_indices_, batch_index_data_.data(),
                   batch_index_data_.size() * sizeof(std::uint32_t), batch_index_capacity_);
  }
  return groups_;
}

void InstanceBuffer::bind_batch() const {
  glBindVertexArray(batch_array_.id());
  // Locations 3..9 have no array here: their current values are used.
  for (GLuint c = 0; c < 4; ++c)
    glVertexAttrib4f(kModelToWorldLocation + c, c == 0 ? 1.0f : 0.0f, c == 1 ? 1.0f : 0.0f,
                     c == 2 ? 1.0f : 0.0f, c == 3 ? 1.0f : 0.0f);
  for (GLuint c = 0; c < 3; ++c)
    glVertexAttrib3f(kNormalToWorldLocation + c, c == 0 ? 1.0f : 0.0f, c == 1 ? 1.0f : 0.0f,
                     c == 2 ? 1.0f : 0.0f);
}

void InstanceBuffer::draw(const GpuModel& model, const InstanceGroup& group) const {
  if (group.batched) {
    bind_batch();
    glDrawElements(GL_TRIANGLES, group.index_count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(static_cast<std::size_t>(group.first_index) *
                                                 sizeof(std::uint32_t)));
    return;
  }
  const GpuMesh& mesh = mesh_of(model, group);
  bind(mesh, group);
  glDrawElementsInstanced(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr, group.count);
}

void InstanceBuffer::bind(const GpuMesh& mesh, const InstanceGroup& group) const {
  glBindVertexArray(mesh.vertex_array.id());
  glBindBuffer(GL_ARRAY_BUFFER, buffer_.id());
  constexpr GLsizei stride = sizeof(Instance);
  const std::size_t base = static_cast<std::size_t>(group.first) * sizeof(Instance);
  auto attribute = [&](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(base + offset));
    glVertexAttribDivisor(location, 1);
  };
  for (GLuint c = 0; c < 4; ++c)
    attribute(kModelToWorldLocation + c, 4,
              offsetof(Instance, model_to_world) + c * sizeof(glm::vec4));
  for (GLuint c = 0; c < 3; ++c)
    attribute(kNormalToWorldLocation + c, 3,
              offsetof(Instance, normal_to_world) + c * sizeof(glm::vec3));
  attribute(kTintLocation, 3, offsetof(Instance, tint));
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

}  // namespace papilio::render::detail
