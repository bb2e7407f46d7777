#include "scene/meadow_plants.h"

#include <algorithm>
#include <cmath>

namespace papilio::scene {
namespace {

// A 32-bit mix (lowbias32, Wellons): cell and seed to well-spread bits.
std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

float unit(std::uint32_t& state) {  // [0, 1)
  state = mix(state + 0x9e3779b9U);
  return static_cast<float>(state >> 8) / 16777216.0f;
}

constexpr glm::vec3 kPetals[] = {
    {0.85f, 0.78f, 0.10f},  // buttercup
    {0.90f, 0.90f, 0.88f},  // daisy
    {0.55f, 0.25f, 0.70f},  // clover
    {0.85f, 0.20f, 0.12f},  // poppy
};

}  // namespace

std::uint64_t plant_cell_key(int cx, int cz) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
         static_cast<std::uint32_t>(cz);
}

bool BareCells::has(int cx, int cz) const {
  return std::binary_search(keys.begin(), keys.end(), plant_cell_key(cx, cz));
}

std::optional<Plant> plant_in_cell(int cx, int cz, std::uint32_t seed) {
  std::uint32_t state = mix(static_cast<std::uint32_t>(cx) * 0x1f1f1f1fU ^
                            mix(static_cast<std::uint32_t>(cz) ^ mix(seed)));
  const float roll = unit(state);
  if (roll >= 0.62f) return std::nullopt;  // bare ground between the plants
  Plant p;
  p.kind = roll < 0.06f ? PlantKind::flower : PlantKind::tuft;
  p.position_xz_m = glm::vec2(cx + unit(state), cz + unit(state)) * kPlantCellM;
  p.turn_rad = 6.2831853f * unit(state);
  if (p.kind == PlantKind::flower) {
    p.height_m = 0.18f + 0.14f * unit(state);
    p.color_linear = kPetals[static_cast<int>(unit(state) * 4) % 4];
  } else {
    p.height_m = 0.10f + 0.16f * unit(state);
    const float g = unit(state);
    p.color_linear = glm::mix(glm::vec3(0.06f, 0.16f, 0.03f), glm::vec3(0.20f, 0.36f, 0.08f), g);
  }
  return p;
}

std::vector<Plant> plants_near(glm::vec2 centre, float radius_m, std::uint32_t seed,
                               const BareCells* bare) {
  std::vector<Plant> plants;
  const int lo_x = static_cast<int>(std::floor((centre.x - radius_m) / kPlantCellM));
  const int hi_x = static_cast<int>(std::floor((centre.x + radius_m) / kPlantCellM));
  const int lo_z = static_cast<int>(std::floor((centre.y - radius_m) / kPlantCellM));
  const int hi_z = static_cast<int>(std::floor((centre.y + radius_m) / kPlantCellM));
  const bool any_bare = bare && !bare->keys.empty();
  for (int cx = lo_x; cx <= hi_x; ++cx)
    for (int cz = lo_z; cz <= hi_z; ++cz) {
      const glm::vec2 cell_centre((cx + 0.5f) * kPlantCellM, (cz + 0.5f) * kPlantCellM);
      if (glm::length(cell_centre - centre) > radius_m) continue;
      if (any_bare && bare->has(cx, cz)) continue;
      if (std::optional<Plant> p = plant_in_cell(cx, cz, seed)) plants.push_back(*p);
    }
  std::sort(plants.begin(), plants.end(), [&](const Plant& a, const Plant& b) {
    return glm::length(a.position_xz_m - centre) > glm::length(b.position_xz_m - centre);
  });
  return plants;
}

}  // namespace papilio::scene
