#include "render/model/clustered_stand_in.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

#include <glm/glm.hpp>

namespace papilio::render::detail {

std::optional<scene::Mesh> clustered_stand_in(const scene::Mesh& mesh, int cells) {
  if (mesh.indices.size() < 3 || mesh.vertices.empty() || cells < 1) return std::nullopt;
  glm::dvec3 lo(1e300), hi(-1e300);
  for (std::uint32_t i : mesh.indices) {
    const glm::dvec3 p(mesh.vertices[i].position);
    if (!std::isfinite(p.x + p.y + p.z)) return std::nullopt;  // min/max would skip a NaN
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const double side = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  if (!(side > 0) || !std::isfinite(side) || !std::isfinite(glm::dot(lo, lo))) return std::nullopt;
  const double cell_m = side / cells;
  auto cell_of = [&](const glm::vec3& p) {
    const glm::dvec3 c = glm::floor((glm::dvec3(p) - lo) / cell_m);
    auto clamp = [&](double v) {
      return static_cast<std::int64_t>(std::clamp(v, 0.0, double(cells)));
    };
    return (clamp(c.x) * (cells + 1) + clamp(c.y)) * (cells + 1) + clamp(c.z);
  };
  // Each cell's new vertex: the mean of the used vertices in it.
  std::map<std::int64_t, std::uint32_t> index_of_cell;
  struct Sum {
    glm::dvec3 position{0.0}, normal{0.0};
    glm::dvec2 uv{0.0};
    int count = 0;
  };
  std::vector<Sum> sums;
  std::vector<std::uint32_t> remap(mesh.vertices.size(), 0);
  std::vector<bool> used(mesh.vertices.size(), false);
  for (std::uint32_t i : mesh.indices) used[i] = true;
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!used[v]) continue;
    const scene::Vertex& x = mesh.vertices[v];
    const auto [it, fresh] =
        index_of_cell.try_emplace(cell_of(x.position), static_cast<std::uint32_t>(sums.size()));
    if (fresh) sums.emplace_back();
    Sum& s = sums[it->second];
    s.position += glm::dvec3(x.position);
    s.normal += glm::dvec3(x.normal);
    s.uv += glm::dvec2(x.uv);
    ++s.count;
    remap[v] = it->second;
  }
  scene::Mesh out;
  out.name = mesh.name + " (far)";
  out.material = mesh.material;
  for (const Sum& s : sums) {
    scene::Vertex v;
    v.position = glm::vec3(s.position / double(s.count));
    const double len = glm::length(s.normal);
    v.normal = len > 1e-12 ? glm::vec3(s.normal / len) : glm::vec3(0, 1, 0);
    v.uv = glm::vec2(s.uv / double(s.count));
    out.vertices.push_back(v);
  }
  std::set<std::array<std::uint32_t, 3>> seen;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = remap[mesh.indices[t]], b = remap[mesh.indices[t + 1]],
                        c = remap[mesh.indices[t + 2]];
    if (a == b || b == c || c == a) continue;
    // The same three cells in the same winding: one triangle (the reverse is
    // the other face, which a single-sided material needs).
    std::array<std::uint32_t, 3> key{a, b, c};
    std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
    if (!seen.insert(key).second) continue;
    out.indices.insert(out.indices.end(), {a, b, c});
  }
  if (out.indices.empty() || 2 * out.indices.size() > mesh.indices.size()) return std::nullopt;
  return out;
}

}  // namespace papilio::render::detail
