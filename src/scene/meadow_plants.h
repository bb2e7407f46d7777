#pragma once
// The meadow's grass tufts and flowers: one or none per 0.35 m cell of the
// ground, its kind, place, turn, size and colour a hash of the cell and the
// seed. So a plant belongs to its patch of ground, not to the camera: frames
// stay a pure function of the scene and the frame number, and a plant seen
// in one frame is there in the next.

#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

namespace papilio::scene {

enum class PlantKind { tuft, flower };

struct Plant {
  PlantKind kind = PlantKind::tuft;
  glm::vec2 position_xz_m{0.0f};
  float turn_rad = 0;
  float height_m = 0;
  glm::vec3 color_linear{0.0f};  // the tuft's blades or the flower's petals
};

inline constexpr float kPlantCellM = 0.35f;
inline constexpr float kPlantRadiusM = 12.0f;   // drawn around the camera; haze beyond
inline constexpr float kTallestPlantM = 0.32f;  // the largest height_m (a flower's)

// Cell (cx, cz) spans [cx, cx + 1) x [cz, cz + 1) times kPlantCellM in x and z.
std::uint64_t plant_cell_key(int cx, int cz);

// The plant that grows in a cell, if any.
std::optional<Plant> plant_in_cell(int cx, int cz, std::uint32_t seed);

// Cells where nothing grows, as the set stands over them (clip/meadow_footprint.h):
// sorted plant_cell_key()s.
struct BareCells {
  std::vector<std::uint64_t> keys;
  bool has(int cx, int cz) const;
};

// Plants of every cell whose centre lies within radius_m of centre_xz_m,
// farthest first (they are drawn back to front), none in `bare`'s cells.
std::vector<Plant> plants_near(glm::vec2 centre_xz_m, float radius_m, std::uint32_t seed,
                               const BareCells* bare = nullptr);

}  // namespace papilio::scene
