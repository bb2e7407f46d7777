#include "scene/model_span.h"

#include <algorithm>
#include <limits>

#include "scene/pose_transforms.h"

namespace papilio::scene {
namespace {}  // namespace

double wingspan_m(const Model& model, const ModelBinding& binding) {
  const std::vector<glm::mat4> world = node_world_transforms(model, binding, anim::Pose{});
  const bool wings = binding.left_wing >= 0 || binding.right_wing >= 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const int node = static_cast<int>(n);
    if (wings && !is_under(model, node, binding.left_wing) &&
        !is_under(model, node, binding.right_wing))
      continue;
    for (int mesh : model.nodes[n].meshes)
      for (const Vertex& v : model.meshes[static_cast<std::size_t>(mesh)].vertices) {
        const double x = (world[n] * glm::vec4(v.position, 1.0f)).x;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
  }
  return hi > lo ? std::max(hi - lo, 1e-3) : 1e-3;
}

}  // namespace papilio::scene
