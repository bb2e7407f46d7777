#pragma once
// Several butterflies' models in one (docs/flocks.md: an instance may bring
// its own model file): the renderer uploads one model, and each butterfly
// draws its own range of its nodes.

#include "scene/model.h"

namespace papilio::scene {

// Appends `other`'s nodes, meshes, materials and textures to `into`, every
// index moved past `into`'s own; `binding` (other's) becomes the same nodes'
// in `into`, with their range. Returns it.
ModelBinding append_model(Model& into, const Model& other, const ModelBinding& binding);

}  // namespace papilio::scene
