#include "render/frame/frame_bounds.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace papilio::render::detail {
namespace {

// Pixels added around every screen box: MSAA samples and rasterisation rules
// reach at most one pixel beyond the projected vertices; two is generous.
constexpr float kScreenMarginPx = 2.0f;
// Shadow texels around the casters' footprint that the ground pass shades:
// rasterisation reaches ~1 texel beyond the footprint, the PCF taps
// (bilinear at +-0.5 texel) another 1.5.
constexpr int kShadowRegionMarginTexels = 3;
// Texels cleared around that region: the PCF taps of its pixels read up to
// 1.5 texels further out.
constexpr int kShadowClearMarginTexels = 3;

// Accumulates the window-space box of line segments given in clip space,
// each clipped to the near plane first (the part behind the camera projects
// nowhere). A convex shape is bounded by its edges. Becomes "whole target"
// for non-finite input.
class ScreenBox {
 public:
  ScreenBox(int width_px, int height_px) : width_(width_px), height_(height_px) {}

  void add_segment(glm::vec4 a, glm::vec4 b) {
    if (!finite(a) || !finite(b)) {
      whole_ = true;
      return;
    }
    // In front of the near plane: z + w >= 0 (GL clip space).
    const float da = a.z + a.w;
    const float db = b.z + b.w;
    if (da < 0.0f && db < 0.0f) return;
    if (da < 0.0f) a = glm::mix(a, b, da / (da - db));
    if (db < 0.0f) b = glm::mix(b, a, db / (db - da));
    add_point(a);
    add_point(b);
  }
  void set_whole() { whole_ = true; }
  // A point in clip space already in front of the near plane.
  void add_point(const glm::vec4& clip) {
    // On or in front of the near plane w > 0 for any sane projection; guard anyway.
    if (!(clip.w > 1e-12f)) {
      whole_ = true;
      return;
    }
    const float x = (clip.x / clip.w * 0.5f + 0.5f) * static_cast<float>(width_);
    const float y = (clip.y / clip.w * 0.5f + 0.5f) * static_cast<float>(height_);
    if (!std::isfinite(x) || !std::isfinite(y)) {
      whole_ = true;
      return;
    }
    lo_ = glm::min(lo_, glm::vec2(x, y));
    hi_ = glm::max(hi_, glm::vec2(x, y));
    any_ = true;
  }
  void grow(float px) { margin_ = std::max(margin_, px); }

  PixelBox box() const {
    if (whole_) return {0, 0, width_, height_};
    if (!any_) return {};
    const auto clamp_to = [](float v, int hi) {
      // Clamp in float first: the box may lie far outside the target.
      return static_cast<int>(std::clamp(v, 0.0f, static_cast<float>(hi)));
    };
    const float m = kScreenMarginPx + margin_;
    return {clamp_to(std::floor(lo_.x - m), width_), clamp_to(std::floor(lo_.y - m), height_),
            clamp_to(std::ceil(hi_.x + m), width_), clamp_to(std::ceil(hi_.y + m), height_)};
  }

 private:
  static bool finite(const glm::vec4& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
  }

  int width_, height_;
  glm::vec2 lo_{INFINITY}, hi_{-INFINITY};
  float margin_ = 0.0f;
  bool any_ = false, whole_ = false;
};

PixelBox grow_clamped(const PixelBox& b, int margin, int size) {
  return {std::max(0, b.x0 - margin), std::max(0, b.y0 - margin), std::min(size, b.x1 + margin),
          std::min(size, b.y1 + margin)};
}

// The screen box of the ground plane y = g inside the view frustum. In
// normalized device coordinates the frustum is the cube [-1, 1]^3 and, with
// world = clip_to_world * (x, y, z, 1), the plane is the zero set of the
// linear f = world.y - g world.w. A pixel's segment (its x, y; z from -1 to
// 1) meets the plane where f changes sign along it, so the lit part of the
// plane is the cube's section by f = 0: a convex polygon whose corners lie on
// the cube's 12 edges, and whose x, y bound every such pixel. (The ground's
// square extent only removes pixels.)
PixelBox ground_view_box(float ground_height_m, const FrameConstants& constants, int width_px,
                         int height_px) {
  const glm::mat4& m = constants.clip_to_world;  // m[column][row]
  const auto f = [&](const glm::vec4& ndc) {
    const glm::vec4 world = m * ndc;
    return static_cast<double>(world.y) - static_cast<double>(ground_height_m) * world.w;
  };
  std::array<glm::vec4, 8> corner;
  std::array<double, 8> value;
  ScreenBox ground(width_px, height_px);
  for (std::size_t i = 0; i < 8; ++i) {
    corner[i] = glm::vec4(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f, 1.0f);
    value[i] = f(corner[i]);
    if (!std::isfinite(value[i])) {
      ground.set_whole();
      return ground.box();
    }
  }
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t bit = 1; bit < 8; bit <<= 1) {
      if ((i & bit) != 0) continue;
      const std::size_t j = i | bit;
      const double a = value[i], b = value[j];
      if (a == 0.0) ground.add_point(corner[i]);
      if (b == 0.0) ground.add_point(corner[j]);
      if ((a < 0.0 && b > 0.0) || (a > 0.0 && b < 0.0))
        ground.add_point(glm::mix(corner[i], corner[j], static_cast<float>(a / (a - b))));
    }
  }
  return ground.box();
}

// The meshes' and the trail's screen box.
PixelBox layer_box(std::span<const PlacedBox> meshes, const scene::FrameDrawList& frame,
                   const FrameConstants& constants, int width_px, int height_px) {
  ScreenBox layer(width_px, height_px);
  for (const PlacedBox& box : meshes) {
    const glm::mat4 to_clip = constants.world_to_clip * box.model_to_world;
    const std::array<glm::vec4, 8> corners = box_corners(box);
    std::array<glm::vec4, 8> clip;
    for (std::size_t i = 0; i < 8; ++i) clip[i] = to_clip * corners[i];
    // The box's 12 edges: corners differing in one bit.
    for (std::size_t i = 0; i < 8; ++i) {
      for (std::size_t bit = 1; bit < 8; bit <<= 1) {
        if ((i & bit) == 0) layer.add_segment(clip[i], clip[i | bit]);
      }
    }
  }
  const std::vector<glm::vec3>& trail = frame.trail.points_m;
  if (trail.size() >= 2) {
    glm::vec4 previous = constants.world_to_clip * glm::vec4(trail.front(), 1.0f);
    for (std::size_t i = 1; i < trail.size(); ++i) {
      const glm::vec4 next = constants.world_to_clip * glm::vec4(trail[i], 1.0f);
      layer.add_segment(previous, next);
      previous = next;
    }
    layer.grow(frame.trail.width_px);  // the quad's half width is width_px / 2
  }
  return layer.box();
}

// The shadow-map texels the meshes' boxes cover, seen from the sun.
PixelBox caster_footprint(std::span<const PlacedBox> meshes, const FrameConstants& constants,
                          int map_size_px) {
  glm::vec2 uv_lo{INFINITY}, uv_hi{-INFINITY};
  for (const PlacedBox& box : meshes) {
    const glm::mat4 to_uv = constants.world_to_shadow_uv * box.model_to_world;
    for (const glm::vec4& corner : box_corners(box)) {
      const glm::vec4 uv = to_uv * corner;
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return {0, 0, map_size_px, map_size_px};
      uv_lo = glm::min(uv_lo, glm::vec2(uv));
      uv_hi = glm::max(uv_hi, glm::vec2(uv));
    }
  }
  const float nf = static_cast<float>(map_size_px);
  // Clamp in float first: a caster far outside the map must not overflow int.
  const auto texel = [nf](float t) { return static_cast<int>(std::clamp(t, -16.0f, nf + 16.0f)); };
  return {texel(std::floor(uv_lo.x * nf)), texel(std::floor(uv_lo.y * nf)),
          texel(std::ceil(uv_hi.x * nf)), texel(std::ceil(uv_hi.y * nf))};
}

// The screen box of the ground (y = ground height) that maps into `region_uv`.
// On that plane the world -> shadow uv map is affine in (x, z):
//   u = du_dx x + du_dz z + u0,  v = dv_dx x + dv_dz z + v0,
// so each uv corner gives (x, z) by inverting that 2x2 matrix.
PixelBox ground_screen_box(const glm::vec4& region_uv, float ground_height_m,
                           const FrameConstants& constants, int width_px, int height_px) {
  const glm::mat4& w = constants.world_to_shadow_uv;  // w[column][row]
  const float g = ground_height_m;
  const double du_dx = w[0][0], du_dz = w[2][0], dv_dx = w[0][1], dv_dz = w[2][1];
  const double det = du_dx * dv_dz - du_dz * dv_dx;
  ScreenBox ground(width_px, height_px);
  if (!(std::fabs(det) > 1e-9) || !std::isfinite(det)) {
    ground.set_whole();
    return ground.box();
  }
  const double u0 = static_cast<double>(w[1][0]) * g + w[3][0];
  const double v0 = static_cast<double>(w[1][1]) * g + w[3][1];
  std::array<glm::vec4, 4> clip;
  for (std::size_t i = 0; i < 4; ++i) {
    // Corners in order around the quad: (u0,v0) (u1,v0) (u1,v1) (u0,v1).
    const bool hi_u = i == 1 || i == 2;
    const bool hi_v = i >= 2;
    const double u = (hi_u ? region_uv.z : region_uv.x) - u0;
    const double v = (hi_v ? region_uv.w : region_uv.y) - v0;
    const double x = (dv_dz * u - du_dz * v) / det;
    const double z = (du_dx * v - dv_dx * u) / det;
    clip[i] =
        constants.world_to_clip * glm::vec4(static_cast<float>(x), g, static_cast<float>(z), 1.0f);
  }
  for (std::size_t i = 0; i < 4; ++i) ground.add_segment(clip[i], clip[(i + 1) % 4]);
  return ground.box();
}

}  // namespace

PixelBox box_intersection(const PixelBox& a, const PixelBox& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

std::vector<PixelBox> box_minus(const PixelBox& outer, const PixelBox& inner) {
  if (outer.empty()) return {};
  const PixelBox cut = box_intersection(outer, inner);
  if (cut.empty()) return {outer};
  std::vector<PixelBox> rest;
  const auto keep = [&rest](const PixelBox& b) {
    if (!b.empty()) rest.push_back(b);
  };
  keep({outer.x0, outer.y0, outer.x1, cut.y0});
  keep({outer.x0, cut.y1, outer.x1, outer.y1});
  keep({outer.x0, cut.y0, cut.x0, cut.y1});
  keep({cut.x1, cut.y0, outer.x1, cut.y1});
  return rest;
}

bool box_may_show(const PlacedBox& box, const glm::mat4& world_to_clip, int width_px, int height_px,
                  float margin_px) {
  // One pixel is 2 / width in normalized device x.
  const float grow_x = 1.0f + 2.0f * margin_px / static_cast<float>(std::max(width_px, 1));
  const float grow_y = 1.0f + 2.0f * margin_px / static_cast<float>(std::max(height_px, 1));
  const glm::mat4 to_clip = world_to_clip * box.model_to_world;
  // Bit k of `outside`: every corner so far is beyond plane k.
  unsigned outside = 0x3f;
  for (const glm::vec4& corner : box_corners(box)) {
    const glm::vec4 c = to_clip * corner;
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !std::isfinite(c.z) || !std::isfinite(c.w))
      return true;
    unsigned beyond = 0;
    if (c.x > grow_x * c.w) beyond |= 1u;
    if (c.x < -grow_x * c.w) beyond |= 2u;
    if (c.y > grow_y * c.w) beyond |= 4u;
    if (c.y < -grow_y * c.w) beyond |= 8u;
    if (c.z > c.w) beyond |= 16u;
    if (c.z < -c.w) beyond |= 32u;
    outside &= beyond;
  }
  return outside == 0;
}

std::array<glm::vec4, 8> box_corners(const PlacedBox& box) {
  std::array<glm::vec4, 8> c;
  for (int i = 0; i < 8; ++i) {
    c[static_cast<std::size_t>(i)] =
        glm::vec4(i & 1 ? box.max_m.x : box.min_m.x, i & 2 ? box.max_m.y : box.min_m.y,
                  i & 4 ? box.max_m.z : box.min_m.z, 1.0f);
  }
  return c;
}

FrameBounds frame_bounds(std::span<const PlacedBox> meshes, const scene::FrameDrawList& frame,
                         const FrameConstants& constants, int width_px, int height_px,
                         int shadow_map_size_px) {
  FrameBounds b;
  b.screen = {0, 0, width_px, height_px};
  if (constants.ground)
    b.ground = ground_view_box(frame.environment.ground_height_m, constants, width_px, height_px);
  // Stage 1: the model layer on screen.
  b.layer = layer_box(meshes, frame, constants, width_px, height_px);
  if (!constants.sun_map()) return b;

  // Stage 2: the shadow map's part the casters touch, grown by what PCF reads.
  const int n = shadow_map_size_px;
  const PixelBox region =
      grow_clamped(caster_footprint(meshes, constants, n), kShadowRegionMarginTexels, n);
  if (region.empty()) return b;  // every caster is outside the map: no shadow on the ground
  b.shadow = true;
  b.shadow_clear = grow_clamped(region, kShadowClearMarginTexels, n);
  const float inv_n = 1.0f / static_cast<float>(n);
  b.shadow_region_uv =
      glm::vec4(static_cast<float>(region.x0) * inv_n, static_cast<float>(region.y0) * inv_n,
                static_cast<float>(region.x1) * inv_n, static_cast<float>(region.y1) * inv_n);

  // Stage 3: where that ground region lies on screen.
  if (!constants.shadows) return b;
  b.shadow_screen = ground_screen_box(b.shadow_region_uv, frame.environment.ground_height_m,
                                      constants, width_px, height_px);
  return b;
}

}  // namespace papilio::render::detail
