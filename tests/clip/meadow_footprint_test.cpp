// Where the set stands on the meadow no plant grows (clip/meadow_footprint.h):
// the bare cells are exactly those whose plant's foot lies under a bed on
// the ground, worked out here from the bed's bounds; a board held higher
// than the tallest plant bares none.
#include "clip/meadow_footprint.h"

#include <gtest/gtest.h>

#include "support/box_mesh.h"

namespace papilio::clip {
namespace {

constexpr double kGroundM = -0.75;
constexpr std::uint32_t kSeed = 3;

// Every cell near a box on the ground is bare exactly when its plant's foot
// lies under the box (every plant is taller than the boxes here, 10 cm at
// least); at least `at_least` of them are.
void expect_bare_under(const glm::dvec3& lo, const glm::dvec3& hi, int at_least) {
  const scene::BareCells bare = meadow_bare_cells({test::box_mesh("box", lo, hi)}, kGroundM, kSeed);
  int under = 0;
  for (int cx = -10; cx <= 10; ++cx)
    for (int cz = -5; cz <= 10; ++cz) {
      const std::optional<scene::Plant> p = scene::plant_in_cell(cx, cz, kSeed);
      const bool foot_under = p && p->position_xz_m.x > lo.x && p->position_xz_m.x < hi.x &&
                              p->position_xz_m.y > lo.z && p->position_xz_m.y < hi.z;
      under += foot_under;
      EXPECT_EQ(bare.has(cx, cz), foot_under) << cx << ", " << cz;
    }
  EXPECT_GE(under, at_least);
  EXPECT_EQ(bare.keys.size(), static_cast<std::size_t>(under));
}

TEST(MeadowFootprint, ThePlantsUnderABedOnTheGroundAreBareAndNoOthers) {
  // 2 m by 1.5 m, 2 mm thick, on the ground: the garden's bed.
  expect_bare_under({-1.0, kGroundM, 0.5}, {1.0, kGroundM + 0.002, 2.0}, 10);
  // A stone 5 cm high: all the plants under it.
  expect_bare_under({-0.5, kGroundM, 0.5}, {0.5, kGroundM + 0.05, 1.5}, 3);
}

TEST(MeadowFootprint, ABoardAboveTheTallestPlantBaresNone) {
  const double above = kGroundM + scene::kTallestPlantM + 0.01;
  const scene::BareCells bare = meadow_bare_cells(
      {test::box_mesh("bench", {-1.0, above, 0.5}, {1.0, above + 0.05, 2.0})}, kGroundM, kSeed);
  EXPECT_TRUE(bare.keys.empty());
}

}  // namespace
}  // namespace papilio::clip
