#pragma once
// How much of an image an object covers, and where: alpha-weighted area and
// centroid of a rendered frame (transparent mode gives the object alone).

#include <cstddef>

#include "base/image.h"

namespace papilio::testing {

struct AlphaCoverage {
  double area_px = 0.0;  // sum of alpha / 255
  double x_px = 0.0;     // centroid, from the left edge
  double y_px = 0.0;     // centroid, from the top edge
};

inline AlphaCoverage alpha_coverage(const papilio::Image& image) {
  AlphaCoverage c;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double a = image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4 + 3] / 255.0;
      c.area_px += a;
      c.x_px += a * (x + 0.5);  // pixel centres
      c.y_px += a * (y + 0.5);
    }
  if (c.area_px > 0) {
    c.x_px /= c.area_px;
    c.y_px /= c.area_px;
  }
  return c;
}

}  // namespace papilio::testing
