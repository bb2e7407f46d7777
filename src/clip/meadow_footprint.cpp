#include "clip/meadow_footprint.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace papilio::clip {

scene::BareCells meadow_bare_cells(const std::vector<world::SolidMesh>& set, double ground_m,
                                   std::uint32_t seed) {
  const double cell_m = scene::kPlantCellM;
  std::unordered_set<std::uint64_t> asked;
  std::vector<std::pair<int, int>> cells;
  double walked = 0;  // cells under the triangles' bounds, overlaps counted each time
  std::vector<world::SolidMesh> low;  // the triangles a plant may reach
  for (const world::SolidMesh& mesh : set) {
    world::SolidMesh kept;
    kept.name = mesh.name;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      glm::dvec3 lo(1e30), hi(-1e30);
      for (std::size_t v = 0; v < 3; ++v) {
        const glm::dvec3 p(mesh.positions_m[mesh.indices[t + v]]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
      if (lo.y > ground_m + scene::kTallestPlantM) continue;
      const double x0 = std::floor(lo.x / cell_m), x1 = std::floor(hi.x / cell_m);
      const double z0 = std::floor(lo.z / cell_m), z1 = std::floor(hi.z / cell_m);
      // Bounded before the cells are walked: a vast triangle is left alone,
      // and the walk stops once it has visited kMaxFootprintCells in all.
      const double area = (x1 - x0 + 1) * (z1 - z0 + 1);
      if (walked + area > static_cast<double>(kMaxFootprintCells)) continue;
      walked += area;
      for (int cx = static_cast<int>(x0); cx <= static_cast<int>(x1); ++cx)
        for (int cz = static_cast<int>(z0); cz <= static_cast<int>(z1); ++cz)
          if (asked.insert(scene::plant_cell_key(cx, cz)).second) cells.emplace_back(cx, cz);
      for (std::size_t v = 0; v < 3; ++v) {
        kept.indices.push_back(static_cast<std::uint32_t>(kept.positions_m.size()));
        kept.positions_m.push_back(mesh.positions_m[mesh.indices[t + v]]);
      }
    }
    if (!kept.indices.empty()) low.push_back(std::move(kept));
  }
  if (low.empty()) return {};
  const world::SolidWorld world(std::move(low), ground_m);
  scene::BareCells bare;
  for (const auto& [cx, cz] : cells) {
    const std::optional<scene::Plant> plant = scene::plant_in_cell(cx, cz, seed);
    if (!plant) continue;
    // From just under the ground, so a bed lying on it is found.
    const glm::dvec3 foot(plant->position_xz_m.x, ground_m - 1e-3, plant->position_xz_m.y);
    if (world.set_above_m(foot, plant->height_m + 1e-3))
      bare.keys.push_back(scene::plant_cell_key(cx, cz));
  }
  std::sort(bare.keys.begin(), bare.keys.end());
  return bare;
}

}  // namespace papilio::clip
