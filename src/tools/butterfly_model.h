#pragma once
// The default butterfly asset (Papilio xuthus at real size), built as plain
// scene::Model data. Frame: metres, +Y up, +Z forward (head), +X to the
// butterfly's left (MODEL.md "Frame and symbols").
//
// Nodes (parents first):
//   butterfly                      root, identity
//     body                         the animated body; origin at the thorax centre
//       thorax, head, abdomen, antenna_left, antenna_right   geometry
//       wing_left                  pivot at the left hinge; wing spans +X
//       wing_right                 pivot at the right hinge; wing spans -X
// The wings are children of the body so they follow its pose; flapping is a
// rotation of the wing node about its local +Z axis: +θ raises the left tip,
// -θ raises the right tip. Hinge to tip is exactly the wing length.

#include "scene/model.h"

namespace papilio::tools {

struct ButterflyOptions {
  double wing_length_m = 0.055;  // MODEL.md L, hinge to forewing apex
  int texture_size_px = 512;     // square wing texture
};

scene::Model make_butterfly_model(const ButterflyOptions& options);

}  // namespace papilio::tools
