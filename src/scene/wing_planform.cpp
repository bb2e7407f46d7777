#include "scene/wing_planform.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "base/input_error.h"
#include "physics/wing_shape.h"
#include "scene/pose_transforms.h"

namespace papilio::scene {
namespace {

// A wing triangle on the wing plane: (span from the hinge, along the body)
// with its texture coordinates.
struct FlatTriangle {
  glm::dvec2 p[3];
  glm::dvec2 uv[3];
  const Material* material;
};

// Whether the renderer keeps a fragment of `m` at `uv`: the texture's alpha
// (nearest texel, repeating, as GL's t = uv.y reads the rows in memory
// order) times the base colour's, against the cut. No cut: opaque.
bool kept(const Model& model, const Material& m, glm::dvec2 uv) {
  if (m.alpha_cutoff <= 0.0f) return true;
  double alpha = m.base_color.a;
  if (m.texture >= 0) {
    const Image& t = model.textures[static_cast<std::size_t>(m.texture)];
    const double u = uv.x - std::floor(uv.x), v = uv.y - std::floor(uv.y);
    const int x = std::min(t.width - 1, static_cast<int>(u * t.width));
    const int y = std::min(t.height - 1, static_cast<int>(v * t.height));
    alpha *= t.rgba[(static_cast<std::size_t>(y) * t.width + x) * 4 + 3] / 255.0;
  }
  return alpha >= m.alpha_cutoff;
}

std::vector<FlatTriangle> flat_triangles(const Model& model, int wing, double side,
                                         const std::vector<glm::mat4>& world) {
  const glm::dvec3 hinge(world[static_cast<std::size_t>(wing)][3]);
  std::vector<FlatTriangle> out;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    if (!is_under(model, static_cast<int>(n), wing)) continue;
    const glm::dmat4 to_world(world[n]);
    for (int mesh_index : model.nodes[n].meshes) {
      const Mesh& mesh = model.meshes[static_cast<std::size_t>(mesh_index)];
      const Material& material = model.materials[static_cast<std::size_t>(mesh.material)];
      for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        FlatTriangle t{{}, {}, &material};
        for (int c = 0; c < 3; ++c) {
          const Vertex& v = mesh.vertices[mesh.indices[i + static_cast<std::size_t>(c)]];
          const glm::dvec3 p(to_world * glm::dvec4(glm::dvec3(v.position), 1.0));
          // Span along world x away from the body (+x for the left wing), chord along z.
          t.p[c] = {side * (p.x - hinge.x), p.z - hinge.z};
          t.uv[c] = glm::dvec2(v.uv);
        }
        out.push_back(t);
      }
    }
  }
  return out;
}

double cross(glm::dvec2 a, glm::dvec2 b) { return a.x * b.y - a.y * b.x; }

SidePlanform measure_side(const Model& model, int wing, double side,
                          const std::vector<glm::mat4>& world, int columns,
                          const std::string& name) {
  const std::vector<FlatTriangle> triangles = flat_triangles(model, wing, side, world);
  double span_hi = 0, z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
  for (const FlatTriangle& t : triangles)
    for (const glm::dvec2& p : t.p) {
      span_hi = std::max(span_hi, p.x);
      z_lo = std::min(z_lo, p.y);
      z_hi = std::max(z_hi, p.y);
    }
  // A wing must reach out from its hinge at least a tenth of a millimetre.
  constexpr double kMinSpanM = 1e-4;
  if (triangles.empty() || !(span_hi >= kMinSpanM) || !(z_hi > z_lo))
    throw InputError("butterfly.wing_shape \"mesh\": the wing node '" + name +
                     "' has no triangles reaching out 0.1 mm or more from its hinge to measure");
  // Square cells over the wing's extent; the chord grid bounded at 8x the
  // span's (in double first: a long thin wing must not overflow the cast).
  const double cell = span_hi / columns;
  const int rows = static_cast<int>(std::min(8.0 * columns, std::ceil((z_hi - z_lo) / cell) + 1.0));
  const double row_m = (z_hi - z_lo) / rows;
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(columns) * rows, 0);
  for (const FlatTriangle& t : triangles) {
    const double area = cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
    if (std::abs(area) < 1e-30) continue;
    double x0 = t.p[0].x, x1 = x0, y0 = t.p[0].y, y1 = y0;
    for (const glm::dvec2& p : t.p) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    // Cell ranges clamped in double, then cast: a triangle far behind the
    // hinge must not overflow an int.
    auto clamped = [](double v, int hi) {
      return static_cast<int>(std::clamp(v, 0.0, double(hi)));
    };
    const int c0 = clamped(std::floor(x0 / cell), columns - 1);
    const int c1 = clamped(std::ceil(x1 / cell), columns - 1);
    const int r0 = clamped(std::floor((y0 - z_lo) / row_m), rows - 1);
    const int r1 = clamped(std::ceil((y1 - z_lo) / row_m), rows - 1);
    if (x1 < 0) continue;  // wholly behind the hinge
    for (int c = c0; c <= c1; ++c)
      for (int r = r0; r <= r1; ++r) {
        const std::size_t k = static_cast<std::size_t>(c) * rows + r;
        if (covered[k]) continue;
        // The cell's centre, in barycentric coordinates of the triangle.
        const glm::dvec2 q((c + 0.5) * cell, z_lo + (r + 0.5) * row_m);
        const double w0 = cross(t.p[1] - q, t.p[2] - q) / area;
        const double w1 = cross(t.p[2] - q, t.p[0] - q) / area;
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        if (kept(model, *t.material, w0 * t.uv[0] + w1 * t.uv[1] + w2 * t.uv[2])) covered[k] = 1;
      }
  }
  SidePlanform s;
  s.planform.chord_m.assign(static_cast<std::size_t>(columns), 0.0);
  int last = -1;
  for (int c = 0; c < columns; ++c) {
    int n = 0;
    for (int r = 0; r < rows; ++r) n += covered[static_cast<std::size_t>(c) * rows + r];
    s.planform.chord_m[static_cast<std::size_t>(c)] = n * row_m;
    s.area_m2 += n * row_m * cell;
    if (n > 0) last = c;
  }
  if (last < 0)
    throw InputError("butterfly.wing_shape \"mesh\": the wing node '" + name +
                     "' is cut away entirely by its texture's alpha");
  s.planform.chord_m.resize(static_cast<std::size_t>(last) + 1);
  s.span_m = (last + 1) * cell;
  s.planform.span_m = s.span_m;
  return s;
}

}  // namespace

WingPlanforms measure_wing_planforms(const Model& model, const ModelBinding& binding, int columns) {
  if (binding.left_wing < 0 || binding.right_wing < 0)
    throw InputError(
        "butterfly.wing_shape \"mesh\" measures the model's wings: bind both ([model] "
        "left_wing_node and right_wing_node)");
  const std::vector<glm::mat4> world = node_world_transforms(model, binding, anim::Pose{});
  WingPlanforms w;
  w.left = measure_side(model, binding.left_wing, 1.0, world, columns,
                        model.nodes[static_cast<std::size_t>(binding.left_wing)].name);
  w.right = measure_side(model, binding.right_wing, -1.0, world, columns,
                         model.nodes[static_cast<std::size_t>(binding.right_wing)].name);
  // Both on one grid of the same cell: the longer side's.
  const SidePlanform& longer = w.left.span_m >= w.right.span_m ? w.left : w.right;
  const SidePlanform& shorter = &longer == &w.left ? w.right : w.left;
  w.mean = longer.planform;
  const double cell = longer.span_m / static_cast<double>(longer.planform.chord_m.size());
  const physics::ChordFunction shorter_chord = physics::chord_function(shorter.planform);
  for (std::size_t i = 0; i < w.mean.chord_m.size(); ++i) {
    const double x = (static_cast<double>(i) + 0.5) * cell;
    const double other = x < shorter.span_m ? shorter_chord(x) : 0.0;
    w.mean.chord_m[i] = 0.5 * (w.mean.chord_m[i] + other);
  }
  return w;
}

}  // namespace papilio::scene
