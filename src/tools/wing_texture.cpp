#include "tools/wing_texture.h"

#include <algorithm>
#include <cmath>

#include "tools/wing_pattern.h"

namespace papilio::tools {
namespace {

using glm::dvec2;
using glm::dvec3;

// sRGB colours of the upperside.
const dvec3 kYellow{246, 231, 152};
const dvec3 kBlack{24, 20, 18};
const dvec3 kBlue{78, 118, 196};
const dvec3 kOrange{232, 112, 36};

double min_distance(const std::vector<Polyline>& lines, dvec2 p) {
  double best = 1e9;
  for (const Polyline& line : lines) best = std::min(best, distance_to_polyline(line, p));
  return best;
}

double nearest(const std::vector<dvec2>& points, dvec2 p) {
  double best = 1e9;
  for (const dvec2& q : points) best = std::min(best, glm::distance(p, q));
  return best;
}

// Veins are hairlines near the base and widen toward the margin, as on the insect.
double vein_half_width(dvec2 p) { return 0.0035 + 0.0055 * p.x; }

dvec3 forewing_colour(const WingPattern& w, dvec2 p) {
  if (min_distance(w.fore_veins, p) < vein_half_width(p)) return kBlack;
  const double d_termen = distance_to_polyline(w.fore_termen, p);
  if (d_termen < 0.125) {
    // Black margin with a row of pale spots (slightly oval, elongated along the veins).
    return nearest(w.fore_margin_spots, p) < 0.021 ? kYellow : kBlack;
  }
  if (distance_to_polyline(w.fore_costa, p) < 0.022 + 0.02 * p.x) return kBlack;
  if (distance_to_polyline(w.fore_inner, p) < 0.01) return kBlack;
  // Two black bars crossing the cell from the costa.
  for (const double bar_x : {0.33, 0.45}) {
    if (p.y > 0.03 && std::abs(p.x - bar_x - 0.15 * (p.y - 0.1)) < 0.02) return kBlack;
  }
  // Black base streaked with fine yellow lines running out along the cell.
  if (p.x < 0.29 - 0.25 * p.y) {
    const double along = p.y - 0.23 * p.x;  // lines parallel to the cell
    const double f = along / 0.032 - std::floor(along / 0.032);
    return (p.x > 0.04 && f < 0.22) ? kYellow : kBlack;
  }
  return kYellow;
}

dvec3 hindwing_colour(const WingPattern& w, dvec2 p) {
  const double d_eye = glm::distance(p, w.eyespot);
  if (d_eye < 0.034) return d_eye < 0.013 ? kBlack : kOrange;  // orange eyespot with a black pupil
  if (min_distance(w.hind_veins, p) < vein_half_width(p)) return kBlack;
  const double d_margin =
      std::min({distance_to_polyline(w.hind_termen, p), distance_to_polyline(w.hind_tail, p),
                p.x > 0.3 ? distance_to_polyline(w.hind_inner, p) : 1e9});
  const bool in_tail = p.y < -0.585 && p.x > 0.43;
  if (d_margin < 0.125 || in_tail) {
    if (nearest(w.hind_lunules, p) < 0.02) return kYellow;
    const double d_blue = nearest(w.hind_blue_spots, p);
    if (d_blue < 0.026) return glm::mix(kBlue, kBlack, std::max(0.0, d_blue - 0.016) / 0.012);
    return kBlack;
  }
  if (distance_to_polyline(w.hind_inner, p) < 0.02) return kBlack;
  return kYellow;
}

}  // namespace

Image paint_wing_texture(int width_px, int height_px) {
  const WingPattern& w = wing_pattern();
  const Polyline fore = w.fore_outline();
  Image texture;
  texture.width = width_px;
  texture.height = height_px;
  texture.rgba.assign(static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px) * 4,
                      0);
  const double z_span = kWingZTop - kWingZBottom;
  const auto to_wing = [&](double column, double row) {
    return dvec2(column / width_px, kWingZTop - row / height_px * z_span);
  };
  for (int row = 0; row < height_px; ++row) {
    for (int column = 0; column < width_px; ++column) {
      // 2x2 supersampled coverage: alpha-to-coverage and mipmaps get a smooth edge.
      int covered = 0;
      for (const double dy : {0.25, 0.75}) {
        for (const double dx : {0.25, 0.75})
          covered += inside_wing(to_wing(column + dx, row + dy)) ? 1 : 0;
      }
      if (covered == 0) continue;  // transparent black: no bright fringe when filtered
      const dvec2 p = to_wing(column + 0.5, row + 0.5);
      const dvec3 colour = inside_polygon(fore, p) ? forewing_colour(w, p) : hindwing_colour(w, p);
      std::uint8_t* texel = &texture.rgba[(static_cast<std::size_t>(row) * width_px + column) * 4];
      for (int c = 0; c < 3; ++c)
        texel[c] = static_cast<std::uint8_t>(std::lround(std::clamp(colour[c], 0.0, 255.0)));
      texel[3] = static_cast<std::uint8_t>(covered * 255 / 4);
    }
  }
  return texture;
}

}  // namespace papilio::tools
