#pragma once
// Internal (CPU only): a far stand-in for any mesh by vertex clustering
// (Rossignac and Borrel 1993): a grid of cubic cells, `cells` along the
// mesh's longest side, each cell's vertices merged into one at their mean
// (normal renormalised, UV averaged), and the triangles that collapse or
// repeat dropped. Where the mesh is a few pixels across (gpu_model.h's
// kFarRadiusPx) a cell is under 3 pixels, and a flock's distant bodies cost a
// fraction of their triangles.

#include <optional>

#include "scene/model.h"

namespace papilio::render::detail {

// Nothing when the mesh is empty, not finite, or keeps over half its triangles.
std::optional<scene::Mesh> clustered_stand_in(const scene::Mesh& mesh, int cells);

}  // namespace papilio::render::detail
