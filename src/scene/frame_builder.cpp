#include "scene/frame_builder.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/pose_transforms.h"
#include "scene/studio_lights.h"

namespace papilio::scene {
namespace {

// A node under a wing node is wing; anything else of a bound model is body.
Surface surface_of(const Model& model, const ModelBinding& binding, int node) {
  for (int n = node; n >= 0; n = model.nodes[static_cast<std::size_t>(n)].parent)
    if (n == binding.left_wing || n == binding.right_wing) return Surface::wing;
  return binding.body >= 0 ? Surface::body : Surface::plain;
}

ModelPart part_of(const Model& model, const ModelBinding& binding, int node) {
  for (int n = node; n >= 0; n = model.nodes[static_cast<std::size_t>(n)].parent) {
    if (n == binding.left_wing) return ModelPart::left_wing;
    if (n == binding.right_wing) return ModelPart::right_wing;
  }
  return ModelPart::body;
}

}  // namespace

std::vector<glm::mat4> butterfly_node_transforms(const Model& model, const ModelBinding& binding,
                                                 const anim::Pose& pose, double scale) {
  std::vector<glm::mat4> world = node_world_transforms(model, binding, pose);
  if (scale == 1.0) return world;
  // About the body's place: the body origin's image under the pose.
  const glm::dvec3 c = pose.body_position_m;
  const glm::mat4 resize(glm::translate(glm::dmat4(1.0), c) *
                         glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) *
                         glm::translate(glm::dmat4(1.0), -c));
  for (glm::mat4& m : world) m = resize * m;
  return world;
}

void append_butterfly(FrameDrawList& f, const Model& model, const ModelBinding& binding,
                      const anim::Pose& pose, double scale, const glm::vec3& tint, int butterfly) {
  const std::vector<glm::mat4> world = butterfly_node_transforms(model, binding, pose, scale);
  const auto end = static_cast<std::size_t>(node_end_of(model, binding));
  for (auto n = static_cast<std::size_t>(binding.first_node); n < end; ++n)
    for (int mesh : model.nodes[n].meshes) {
      DrawItem item{mesh, world[n], surface_of(model, binding, static_cast<int>(n)),
                    part_of(model, binding, static_cast<int>(n)), tint};
      item.butterfly = butterfly;
      f.items.push_back(item);
    }
}

FrameDrawList build_frame(const Model& model, const ModelBinding& binding, const anim::Track& track,
                          const anim::Pose& pose, const anim::Pose& camera_pose,
                          const FrameSettings& s) {
  FrameDrawList f;
  f.camera = camera_view(s.camera, camera_pose, s.stroke_period_s, s.aspect_ratio);
  f.environment = s.environment;
  f.sun = s.sun;
  if (s.environment.style == EnvironmentStyle::studio) place_studio_lights(f);
  append_butterfly(f, model, binding, pose, 1.0, glm::vec3(1.0f), 0);
  f.shadow_radius_m = s.shadow_radius_m;
  // The map covers where the shadow falls: down the sun's rays from the body
  // to the ground (a low sun casts it metres away), or under it for a sun at
  // or below the horizon.
  const glm::dvec3 body = pose.body_position_m;
  const glm::dvec3 to_sun = glm::normalize(glm::dvec3(f.sun.direction_to_sun));
  const double height = body.y - s.environment.ground_height_m;
  const glm::dvec3 shadow =
      to_sun.y > 1e-3 && height > 0 ? body - to_sun * (height / to_sun.y) : body;
  f.shadow_focus_m = glm::vec3(shadow.x, s.environment.ground_height_m, shadow.z);
  if (s.trail && !track.path_m.empty()) {
    // The path up to this instant, then the body itself, so the trail meets it.
    const double dt = track.path_interval_s;
    const auto last = std::min(track.path_m.size() - 1,
                               static_cast<std::size_t>(std::floor(pose.t_s / dt + 1e-9)));
    const auto span = static_cast<std::size_t>(std::llround(s.trail_length_s / dt));
    const std::size_t first = last > span ? last - span : 0;
    for (std::size_t i = first; i <= last; ++i) f.trail.points_m.emplace_back(track.path_m[i]);
    f.trail.points_m.emplace_back(pose.body_position_m);
  }
  f.items.insert(f.items.end(), s.set_items.begin(), s.set_items.end());
  return f;
}

}  // namespace papilio::scene
