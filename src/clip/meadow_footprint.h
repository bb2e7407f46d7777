#pragma once
// Where the set stands on the meadow (docs/set.md#the-meadow-round-the-set):
// the cells whose plant would grow up into the set (a bed, a stone, a
// fence's foot), so that plants, drawn in depth among the set's meshes, do
// not grow through it. One vertical ray at the stem: a blade leaning out
// (up to 0.35 of the plant's height) may still touch a stone beside it.
// Grass still grows under what stands higher than it.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "scene/meadow_plants.h"
#include "world/solid_world.h"

namespace papilio::clip {

// At most this many cells are walked under the low triangles' bounds
// (about 0.5 km² of footprint, overlaps counted each time); past that, the
// rest grow as before.
inline constexpr std::size_t kMaxFootprintCells = std::size_t{1} << 22;

// A cell is bare when a surface of `set` (placed, in the world) lies
// straight above its plant's foot, lower than the plant's top. Only
// triangles that come lower than the tallest plant are looked at (Embree is
// given those alone), and only the cells under their bounds asked.
scene::BareCells meadow_bare_cells(const std::vector<world::SolidMesh>& set, double ground_m,
                                   std::uint32_t seed);

}  // namespace papilio::clip
