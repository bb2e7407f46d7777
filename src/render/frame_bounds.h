#pragma once
// Internal (CPU only): conservative boxes that bound where a frame's passes
// can change anything, so llvmpipe only rasterises and shades those pixels.
//
//  - layer: the screen box of the model layer (meshes + trail). The layer is
//    cleared, drawn and composited only inside it; outside it the layer is
//    empty (alpha 0), so the composite would change nothing there.
//  - shadow: the shadow-map texels the casters can cover (their bounding
//    boxes seen from the sun), the region of the ground they can darken
//    (those texels plus the PCF reach), the texels to clear (that region plus
//    what its PCF taps read) and the screen box of that ground region.
//
// Each box is a function of the frame alone (no state from earlier frames),
// and nothing outside a box is ever read, so frames stay a pure function of
// their draw list. Where a box cannot be bounded (a point behind the camera,
// a sun in the ground plane, non-finite input) it is the whole target.

#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_constants.h"
#include "scene/draw_list.h"

namespace papilio::render::detail {

// Integer pixel (or texel) box [x0, x1) x [y0, y1), y up as in GL windows.
struct PixelBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

struct FrameBounds {
  PixelBox layer;               // screen pixels
  bool shadow = false;          // some caster lies within the shadow map
  PixelBox shadow_clear;        // shadow-map texels to clear (and draw into)
  glm::vec4 shadow_region_uv{0.0f};  // (u0, v0, u1, v1): ground that may be shadowed
  PixelBox shadow_screen;       // screen pixels of that ground region
};

// A mesh's own bounding box (metres, in its node's frame) where this frame places it.
struct PlacedBox {
  glm::vec3 min_m{0.0f};
  glm::vec3 max_m{0.0f};
  glm::mat4 model_to_world{1.0f};
};

// The box's corners in its node's frame (w = 1); corner i takes max on axis k
// where bit k of i is set.
std::array<glm::vec4, 8> box_corners(const PlacedBox& box);

// `meshes` are the frame's drawn (non-empty) meshes; the trail and the ground
// height come from `frame`.
FrameBounds frame_bounds(std::span<const PlacedBox> meshes, const scene::FrameDrawList& frame,
                         const FrameConstants& constants, int width_px, int height_px,
                         int shadow_map_size_px);

}  // namespace papilio::render::detail
