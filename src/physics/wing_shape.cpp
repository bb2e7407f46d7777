#include "physics/wing_shape.h"

#include <array>
#include <cmath>

namespace papilio::physics {

ChordFunction chord_function(WingShape shape, double L, double W) {
  switch (shape) {
    case WingShape::narrowing:
      return [L, W](double x) { return W * (1.0 - x / L); };
    case WingShape::widening:
      return [L, W](double x) { return W * x / L; };
    case WingShape::rectangle:
      return [W](double) { return W / 2.0; };
    case WingShape::mesh:
      break;  // needs its planform: chord_function(butterfly)
  }
  return [](double) { return 0.0; };
}

ChordFunction chord_function(const Planform& p) {
  const auto n = p.chord_m.size();
  if (n == 0 || p.span_m <= 0) return [](double) { return 0.0; };
  const double cell = p.span_m / static_cast<double>(n);
  return [chord = p.chord_m, cell, n](double x) {
    const double u = x / cell - 0.5;  // in cells from the first centre
    if (u <= 0) return chord.front();
    if (u >= static_cast<double>(n - 1)) return chord.back();
    const auto i = static_cast<std::size_t>(u);
    const double f = u - static_cast<double>(i);
    return chord[i] + f * (chord[i + 1] - chord[i]);
  };
}

ChordFunction chord_function(const ButterflyParams& b) {
  if (b.wing_shape == WingShape::mesh) return chord_function(b.planform);
  return chord_function(b.wing_shape, b.wing_length_m, b.wing_width_m);
}

std::string_view wing_shape_name(WingShape shape) {
  switch (shape) {
    case WingShape::narrowing:
      return "narrowing";
    case WingShape::widening:
      return "widening";
    case WingShape::rectangle:
      return "rectangle";
    case WingShape::mesh:
      return "mesh";
  }
  return "?";
}

std::optional<WingShape> parse_wing_shape(std::string_view name) {
  for (WingShape s :
       {WingShape::narrowing, WingShape::widening, WingShape::rectangle, WingShape::mesh})
    if (wing_shape_name(s) == name) return s;
  return std::nullopt;
}

double span_moment(const ChordFunction& chord, double L, int k) {
  // 4-point Gauss-Legendre on 64 equal panels.
  static constexpr std::array<double, 4> nodes = {-0.8611363115940526, -0.3399810435848563,
                                                  0.3399810435848563, 0.8611363115940526};
  static constexpr std::array<double, 4> weights = {0.3478548451374538, 0.6521451548625461,
                                                    0.6521451548625461, 0.3478548451374538};
  constexpr int panels = 64;
  const double width = L / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * width;
    double panel = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const double x = mid + 0.5 * width * nodes[i];
      panel += weights[i] * std::pow(x, k) * chord(x);
    }
    sum += panel * 0.5 * width;
  }
  return sum;
}

SpanMoments span_moments(const ChordFunction& chord, double L) {
  return {span_moment(chord, L, 2), span_moment(chord, L, 3)};
}

}  // namespace papilio::physics
