// MODEL.md §2: quadrature of S2, S3 against the closed forms of eqs. 4 and 6.
#include "physics/wing_shape.h"

#include <cmath>

#include <gtest/gtest.h>

#include "physics/analysis.h"

namespace papilio::physics {
namespace {

constexpr double L = 0.055, W = 0.05;

// Closed forms: S2 = ∫x² c dx, S3 = ∫x³ c dx for eq. 3's chords.
struct Closed {
  WingShape shape;
  double s2, s3;
};
const Closed kClosed[] = {
    {WingShape::narrowing, W* L* L* L / 12.0, W* L* L* L* L / 20.0},
    {WingShape::widening, W* L* L* L / 4.0, W* L* L* L* L / 5.0},
    {WingShape::rectangle, W* L* L* L / 6.0, W* L* L* L* L / 8.0},
};

TEST(SpanMoments, QuadratureMatchesClosedFormsToOneInABillion) {
  for (const Closed& c : kClosed) {
    const SpanMoments m = span_moments(chord_function(c.shape, L, W), L);
    EXPECT_NEAR(m.s2_m4 / c.s2, 1.0, 1e-9) << wing_shape_name(c.shape);
    EXPECT_NEAR(m.s3_m5 / c.s3, 1.0, 1e-9) << wing_shape_name(c.shape);
  }
}

TEST(SpanMoments, QuadratureHandlesANonPolynomialChord) {
  // A smooth non-polynomial planform, c = W sin(pi x / L): S2 = W L^3 (pi^2 - 4) / pi^3.
  const double pi = std::acos(-1.0);
  const ChordFunction chord = [pi](double x) { return W * std::sin(pi * x / L); };
  EXPECT_NEAR(span_moment(chord, L, 2) / (W * L * L * L * (pi * pi - 4) / (pi * pi * pi)), 1.0,
              1e-9);
}

TEST(ShapeAnalysis, CoefficientsEqualThePapersFractions) {
  for (const ShapeReport& r : analyze_shapes(AirParams{}, L, W)) {
    EXPECT_NEAR(r.force_coefficient / r.paper_force_coefficient, 1.0, 1e-9);
    EXPECT_NEAR(r.torque_coefficient / r.paper_torque_coefficient, 1.0, 1e-9);
  }
}

TEST(ShapeAnalysis, WideningIsBestPerSpeedAndNarrowingPerTorque) {
  const auto r = analyze_shapes(AirParams{}, L, W);  // narrowing, widening, rectangle
  ASSERT_EQ(r.size(), 3u);
  EXPECT_GT(r[1].speed_efficiency_kg_m, r[0].speed_efficiency_kg_m);
  EXPECT_GT(r[1].speed_efficiency_kg_m, r[2].speed_efficiency_kg_m);
  EXPECT_GT(r[0].torque_efficiency_per_m, r[1].torque_efficiency_per_m);
  EXPECT_GT(r[0].torque_efficiency_per_m, r[2].torque_efficiency_per_m);
}

TEST(WingShapeNames, RoundTrip) {
  for (WingShape s : {WingShape::narrowing, WingShape::widening, WingShape::rectangle})
    EXPECT_EQ(parse_wing_shape(wing_shape_name(s)), s);
  EXPECT_FALSE(parse_wing_shape("elliptic").has_value());
}

}  // namespace
}  // namespace papilio::physics
