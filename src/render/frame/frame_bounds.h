#pragma once
// Internal (CPU only): conservative boxes that bound where a frame's passes
// can change anything, so llvmpipe only rasterises and shades those pixels.
//
//  - ground: the screen box of the pixels whose view segment (near to far
//    plane) can meet the ground plane; outside it every pixel is sky.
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

#include "render/frame/frame_constants.h"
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
  PixelBox screen;                   // the whole target
  PixelBox ground;                   // screen pixels that may show the ground
  PixelBox layer;                    // screen pixels
  bool shadow = false;               // some caster lies within the shadow map
  PixelBox shadow_clear;             // shadow-map texels to clear (and draw into)
  glm::vec4 shadow_region_uv{0.0f};  // (u0, v0, u1, v1): ground that may be shadowed
  PixelBox shadow_screen;            // screen pixels of that ground region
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

PixelBox box_intersection(const PixelBox& a, const PixelBox& b);
// False only where the box lies wholly outside the view frustum grown by
// `margin_px` on every side: all eight corners beyond one clip plane. So
// nothing drawn inside the box (grown by up to margin_px on screen) can reach
// a pixel of a box found invisible.
bool box_may_show(const PlacedBox& box, const glm::mat4& world_to_clip, int width_px, int height_px,
                  float margin_px);

// `outer` less `inner`: at most four boxes (the rows below and above
// `inner`, then the columns left and right of it), none empty.
std::vector<PixelBox> box_minus(const PixelBox& outer, const PixelBox& inner);

// `meshes` are the frame's drawn (non-empty) meshes; the trail and the ground
// height come from `frame`.
FrameBounds frame_bounds(std::span<const PlacedBox> meshes, const scene::FrameDrawList& frame,
                         const FrameConstants& constants, int width_px, int height_px,
                         int shadow_map_size_px);

}  // namespace papilio::render::detail
