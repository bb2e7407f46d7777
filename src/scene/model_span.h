#pragma once
// The butterfly's wingspan as the cameras frame it: the model's wings level
// (θ = 0, no pitch), measured across the body (world x at heading 0).

#include "scene/model.h"

namespace papilio::scene {

// Over the wing nodes' meshes and their descendants' (the whole model when no
// wing is bound); at least 1 mm.
double wingspan_m(const Model& model, const ModelBinding& binding);

}  // namespace papilio::scene
