#pragma once
// The planform of the model's own wings (MODEL.md §8 "Planform",
// docs/cameras-and-look.md "Your own wings"): with the wings level (the rest pose, θ = 0), each
// wing's triangles, kept where the texture's alpha passes the material's cut as the renderer keeps
// them, are projected onto the wing plane (world y = 0) and measured along the span from the hinge:
// c(x_s) is the wing's extent along the body axis at span x_s. Fore- and hindwings may be separate
// nodes: all under a wing node count, their union (overlap counted once) per side.

#include <vector>

#include "physics/params.h"
#include "scene/model.h"

namespace papilio::scene {

struct SidePlanform {
  double span_m = 0;           // hinge to the farthest covered point
  double area_m2 = 0;          // ∫ c dx_s
  physics::Planform planform;  // chord samples over [0, span]
};

struct WingPlanforms {
  SidePlanform left, right;
  // One wing for the flight equations (eqs. 8-9 take both wings as twice one):
  // the two sides' chords averaged over the longer span.
  physics::Planform mean;
};

// Sampled on a grid of `columns` cells along the span and as many along the
// chord as keep the cells square. InputError when no wing is bound, or a
// wing covers nothing (naming the node).
WingPlanforms measure_wing_planforms(const Model& model, const ModelBinding& binding,
                                     int columns = 2048);

}  // namespace papilio::scene
