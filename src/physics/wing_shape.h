#pragma once
// Wing planforms (MODEL.md §2, paper Fig. 2 and eq. 3) and their span moments.

#include <functional>
#include <optional>
#include <string_view>

#include "physics/params.h"

namespace papilio::physics {

// Chord c(x_s) in metres at span x_s in [0, L].
using ChordFunction = std::function<double(double x_s_m)>;

ChordFunction chord_function(WingShape shape, double wing_length_m, double wing_width_m);
// The butterfly's own: its shape's, or its measured planform's for WingShape::mesh.
ChordFunction chord_function(const ButterflyParams& butterfly);
ChordFunction chord_function(const Planform& planform);

std::string_view wing_shape_name(WingShape shape);
std::optional<WingShape> parse_wing_shape(std::string_view name);

// S_k = ∫_0^L x_s^k c(x_s) dx_s by composite Gauss-Legendre quadrature.
// Exact for polynomial chords of degree <= 7 - k; converges fast for smooth ones.
double span_moment(const ChordFunction& chord, double wing_length_m, int k);

struct SpanMoments {
  double s2_m4 = 0;  // ∫ x² c dx, drives the force
  double s3_m5 = 0;  // ∫ x³ c dx, drives the hinge torque
};

SpanMoments span_moments(const ChordFunction& chord, double wing_length_m);

}  // namespace papilio::physics
