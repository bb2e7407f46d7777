#include "tools/wing_pattern.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace papilio::tools {
namespace {

using glm::dvec2;

// Catmull-Rom through the control points: smooth margins from a few numbers.
Polyline smooth(const Polyline& control, int samples_per_span = 8) {
  if (control.size() < 3) return control;
  Polyline out;
  const auto at = [&](int i) {
    return control[static_cast<std::size_t>(std::clamp(i, 0, int(control.size()) - 1))];
  };
  for (int i = 0; i + 1 < static_cast<int>(control.size()); ++i) {
    const dvec2 p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
    for (int s = 0; s < samples_per_span; ++s) {
      const double t = double(s) / samples_per_span;
      const double t2 = t * t, t3 = t2 * t;
      out.push_back(0.5 *
                    ((2.0 * p1) + (-p0 + p2) * t + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2 +
                     (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * t3));
    }
  }
  out.push_back(control.back());
  return out;
}

double length(const Polyline& line) {
  double total = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) total += glm::distance(line[i - 1], line[i]);
  return total;
}

// Point at fraction t of the arc length.
dvec2 point_at(const Polyline& line, double t) {
  double remaining = std::clamp(t, 0.0, 1.0) * length(line);
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double segment = glm::distance(line[i - 1], line[i]);
    if (remaining <= segment && segment > 0.0)
      return glm::mix(line[i - 1], line[i], remaining / segment);
    remaining -= segment;
  }
  return line.back();
}

// Vein: a gently bowed quadratic curve from a to b.
Polyline vein(dvec2 a, dvec2 b, double bow = 0.0) {
  const dvec2 d = b - a;
  const dvec2 mid = 0.5 * (a + b) + bow * dvec2(-d.y, d.x);
  Polyline out;
  for (int i = 0; i <= 12; ++i) {
    const double t = i / 12.0;
    out.push_back((1 - t) * (1 - t) * a + 2 * (1 - t) * t * mid + t * t * b);
  }
  return out;
}

// Inward point `depth` from the margin at fraction t, pointing toward `centre`.
dvec2 inset(const Polyline& margin, double t, dvec2 centre, double depth) {
  const dvec2 p = point_at(margin, t);
  return p + depth * glm::normalize(centre - p);
}

WingPattern make_pattern() {
  WingPattern w;
  w.fore_costa = smooth({{0.00, 0.05},
                         {0.12, 0.10},
                         {0.30, 0.145},
                         {0.50, 0.175},
                         {0.70, 0.195},
                         {0.86, 0.20},
                         {0.95, 0.192},
                         {1.00, 0.17}});
  w.fore_termen = smooth({{1.00, 0.17},
                          {0.995, 0.12},
                          {0.975, 0.05},
                          {0.94, -0.03},
                          {0.895, -0.10},
                          {0.845, -0.155},
                          {0.80, -0.185}});
  w.fore_inner = smooth({{0.80, -0.185},
                         {0.64, -0.17},
                         {0.45, -0.125},
                         {0.26, -0.075},
                         {0.10, -0.03},
                         {0.00, -0.01}});

  w.hind_front =
      smooth({{0.00, 0.01}, {0.16, -0.01}, {0.36, -0.05}, {0.53, -0.10}, {0.63, -0.165}});
  w.hind_termen =
      smooth({{0.63, -0.165}, {0.685, -0.26}, {0.67, -0.37}, {0.615, -0.47}, {0.535, -0.545}});
  w.hind_tail = smooth({{0.535, -0.545},
                        {0.522, -0.61},
                        {0.505, -0.675},
                        {0.49, -0.72},
                        {0.47, -0.73},
                        {0.455, -0.71},
                        {0.458, -0.645},
                        {0.462, -0.59}},
                       6);
  w.hind_inner = smooth({{0.462, -0.59},
                         {0.40, -0.60},
                         {0.33, -0.615},
                         {0.26, -0.61},
                         {0.20, -0.575},
                         {0.14, -0.50},
                         {0.085, -0.38},
                         {0.045, -0.23},
                         {0.015, -0.09},
                         {0.00, 0.01}});

  // Forewing venation: a discal cell, veins radiating from its end to the margins.
  const dvec2 fore_cell_top_end{0.50, 0.105};
  const dvec2 fore_cell_bottom_end{0.47, -0.01};
  const dvec2 fore_cell_end = 0.5 * (fore_cell_top_end + fore_cell_bottom_end);
  w.fore_veins.push_back(vein({0.01, 0.04}, fore_cell_top_end, 0.03));
  w.fore_veins.push_back(vein({0.01, 0.00}, fore_cell_bottom_end, -0.02));
  w.fore_veins.push_back(vein(fore_cell_top_end, fore_cell_bottom_end));
  w.fore_veins.push_back(vein({0.20, 0.085}, point_at(w.fore_costa, 0.55), 0.02));  // R1
  w.fore_veins.push_back(vein({0.40, 0.10}, point_at(w.fore_costa, 0.75), 0.02));   // R2
  const double fore_ends[] = {0.02, 0.14, 0.28, 0.43, 0.58, 0.74};
  for (const double t : fore_ends) {
    w.fore_veins.push_back(vein(glm::mix(fore_cell_top_end, fore_cell_bottom_end, t * 1.2 - 0.05),
                                point_at(w.fore_termen, t), -0.04));
  }
  w.fore_veins.push_back(vein({0.30, -0.005}, point_at(w.fore_termen, 0.89), 0.05));  // Cu2
  w.fore_veins.push_back(vein({0.02, -0.01}, {0.79, -0.178}, 0.03));                  // anal vein
  // Pale spots between the veins, inside the black margin.
  const double fore_spot_ts[] = {0.075, 0.21, 0.355, 0.505, 0.66, 0.815, 0.945};
  for (const double t : fore_spot_ts)
    w.fore_margin_spots.push_back(inset(w.fore_termen, t, fore_cell_end, 0.05));

  // Hind wing venation: cell near the base, veins fanning out, one into the tail.
  const dvec2 hind_cell_end{0.30, -0.23};
  w.hind_veins.push_back(vein({0.01, -0.01}, {0.33, -0.18}, 0.02));
  w.hind_veins.push_back(vein({0.01, -0.03}, {0.27, -0.28}, -0.02));
  w.hind_veins.push_back(vein({0.33, -0.18}, {0.27, -0.28}));
  const double hind_ends[] = {0.0, 0.22, 0.45, 0.68, 0.9};
  for (const double t : hind_ends) {
    w.hind_veins.push_back(vein(glm::mix(dvec2{0.33, -0.18}, dvec2{0.27, -0.28}, t * 0.8),
                                point_at(w.hind_termen, t), -0.03));
  }
  w.hind_veins.push_back(vein({0.27, -0.28}, point_at(w.hind_tail, 0.5), -0.03));  // into the tail
  w.hind_veins.push_back(vein({0.20, -0.26}, {0.33, -0.60}, 0.02));
  w.hind_veins.push_back(vein({0.03, -0.05}, {0.20, -0.56}, 0.04));  // anal vein
  // Scallops between the vein ends on the outer margin.
  const double scallop_ts[] = {0.11, 0.335, 0.565, 0.79};
  for (const double t : scallop_ts) {
    const dvec2 outward = inset(w.hind_termen, t, hind_cell_end, -0.021);
    w.hind_lunules.push_back(inset(w.hind_termen, t, hind_cell_end, 0.036));
    w.hind_blue_spots.push_back(inset(w.hind_termen, t, hind_cell_end, 0.085));
    w.scallops.push_back({outward.x, outward.y, 0.03});
  }
  w.hind_lunules.push_back({0.40, -0.575});
  w.hind_blue_spots.push_back({0.40, -0.52});
  w.eyespot = {0.275, -0.565};
  return w;
}

}  // namespace

Polyline WingPattern::fore_outline() const {
  Polyline out = fore_costa;
  out.insert(out.end(), fore_termen.begin() + 1, fore_termen.end());
  out.insert(out.end(), fore_inner.begin() + 1, fore_inner.end());
  return out;
}

Polyline WingPattern::hind_outline() const {
  Polyline out = hind_front;
  for (const Polyline* part : {&hind_termen, &hind_tail, &hind_inner}) {
    out.insert(out.end(), part->begin() + 1, part->end());
  }
  return out;
}

const WingPattern& wing_pattern() {
  static const WingPattern pattern = make_pattern();
  return pattern;
}

bool inside_polygon(const Polyline& polygon, glm::dvec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const glm::dvec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x)
      inside = !inside;
  }
  return inside;
}

double distance_to_polyline(const Polyline& line, glm::dvec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const glm::dvec2 a = line[i - 1], d = line[i] - a;
    const double len2 = glm::dot(d, d);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, glm::distance(p, a + t * d));
  }
  return best;
}

bool inside_wing(glm::dvec2 p) {
  static const Polyline fore = wing_pattern().fore_outline();
  static const Polyline hind = wing_pattern().hind_outline();
  if (inside_polygon(fore, p)) return true;
  if (!inside_polygon(hind, p)) return false;
  for (const glm::dvec3& bite : wing_pattern().scallops) {
    if (glm::distance(p, glm::dvec2(bite.x, bite.y)) < bite.z) return false;
  }
  return true;
}

}  // namespace papilio::tools
