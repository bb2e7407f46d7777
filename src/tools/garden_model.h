#pragma once
// The shipped set (assets/garden.glb, docs/set.md): a small garden bed as
// plain scene::Model data. Frame: metres, +Y up from the garden's ground at
// y = 0, +Z forward (MODEL.md's axes, which are glTF's); the bed runs from
// z = 0.8 to 9.5 m across x = -1.5..1.5 m.
//
// Nodes, each a matte by its name:
//   bed                       the soil, a flat patch 2 mm over the ground
//   flower_01 .. flower_NN    a stem (smooth), two leaves and an open head
//                             (a centre and petals); heads 0.3-0.85 m up
//   stone                     a squashed, dented ball (smooth normals)
//   fence                     a low fence across z = 6.8 m with a 0.36 m gap
// Leaves and petals are double-sided quads cut out by their textures' alpha
// (glTF alphaMode MASK); the textures are sRGB, drawn here.

#include <cstdint>

#include "scene/model.h"

namespace papilio::tools {

struct GardenOptions {
  int flowers = 18;
  std::uint64_t seed = 7;  // where the flowers grow and how tall
  int texture_size_px = 64;
};

scene::Model make_garden_model(const GardenOptions& options);

}  // namespace papilio::tools
