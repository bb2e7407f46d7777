// The meadow's plants belong to their ground: the same cell holds the same
// plant whatever the query, a seed makes another meadow, and they come back
// to front.
#include "scene/meadow_plants.h"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>

#include <gtest/gtest.h>

namespace papilio::scene {
namespace {

std::map<std::pair<int, int>, Plant> by_cell(const std::vector<Plant>& plants) {
  std::map<std::pair<int, int>, Plant> cells;
  for (const Plant& p : plants)
    cells[{static_cast<int>(std::floor(p.position_xz_m.x / kPlantCellM)),
           static_cast<int>(std::floor(p.position_xz_m.y / kPlantCellM))}] = p;
  return cells;
}

TEST(MeadowPlants, ACellsPlantDoesNotDependOnWhereTheCameraIs) {
  const auto here = by_cell(plants_near({0.0f, 10.0f}, 6.0f, 1));
  const auto there = by_cell(plants_near({3.0f, 12.0f}, 6.0f, 1));
  int shared = 0;
  for (const auto& [cell, plant] : here) {
    const auto it = there.find(cell);
    if (it == there.end()) continue;
    ++shared;
    EXPECT_EQ(it->second.position_xz_m, plant.position_xz_m);
    EXPECT_EQ(it->second.height_m, plant.height_m);
    EXPECT_EQ(it->second.kind, plant.kind);
  }
  EXPECT_GT(shared, 200);
}

TEST(MeadowPlants, DensityKindsSeedAndOrder) {
  const glm::vec2 centre(1.0f, 2.0f);
  const std::vector<Plant> plants = plants_near(centre, 10.0f, 7);
  const double cells = 3.14159265 * 100.0 / (kPlantCellM * kPlantCellM);
  EXPECT_NEAR(plants.size() / cells, 0.62, 0.05);  // most cells grow something
  int flowers = 0;
  for (const Plant& p : plants) {
    flowers += p.kind == PlantKind::flower;
    EXPECT_GT(p.height_m, 0.05f);
    EXPECT_LT(p.height_m, 0.4f);
  }
  EXPECT_NEAR(static_cast<double>(flowers) / plants.size(), 0.06 / 0.62, 0.03);
  for (std::size_t i = 1; i < plants.size(); ++i)  // farthest first
    EXPECT_GE(glm::length(plants[i - 1].position_xz_m - centre),
              glm::length(plants[i].position_xz_m - centre));
  EXPECT_NE(by_cell(plants_near(centre, 10.0f, 8)).begin()->second.position_xz_m,
            by_cell(plants).begin()->second.position_xz_m);
}

// A bare cell grows nothing; every other keeps the plant it had, the one
// plant_in_cell gives it; and no plant is taller than kTallestPlantM.
TEST(MeadowPlants, BareCellsGrowNothingAndTheRestAreUnchanged) {
  const auto all = by_cell(plants_near({0.0f, 0.0f}, 4.0f, 7));
  BareCells bare;
  for (const auto& [cell, plant] : all)
    if ((cell.first + cell.second) % 3 == 0)
      bare.keys.push_back(plant_cell_key(cell.first, cell.second));
  std::sort(bare.keys.begin(), bare.keys.end());
  ASSERT_GT(bare.keys.size(), 50u);
  const auto kept = by_cell(plants_near({0.0f, 0.0f}, 4.0f, 7, &bare));
  EXPECT_EQ(kept.size() + bare.keys.size(), all.size());
  for (const auto& [cell, plant] : all) {
    const std::optional<Plant> own = plant_in_cell(cell.first, cell.second, 7);
    ASSERT_TRUE(own);
    EXPECT_EQ(own->position_xz_m, plant.position_xz_m);
    EXPECT_LE(plant.height_m, kTallestPlantM);
    EXPECT_EQ(bare.has(cell.first, cell.second), !kept.count(cell));
  }
}

}  // namespace
}  // namespace papilio::scene
