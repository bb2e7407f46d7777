// The path's curve: through every waypoint, straight where they are in line,
// and with curvature that does not jump at a waypoint (so neither does the bank).
#include "plan/smooth_curve.h"

#include <cmath>

#include <gtest/gtest.h>

namespace papilio::plan {
namespace {

constexpr int kPerLeg = 50;

// Curvature at sample i from its neighbours (turning angle over the mean step).
double curvature_at(const std::vector<glm::dvec3>& c, std::size_t i) {
  const glm::dvec3 a = c[i] - c[i - 1], b = c[i + 1] - c[i];
  const double cosine = glm::dot(a, b) / (glm::length(a) * glm::length(b));
  return std::acos(std::min(1.0, cosine)) / (0.5 * (glm::length(a) + glm::length(b)));
}

TEST(SmoothCurve, PassesThroughEveryPointExactly) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {1, 0.5, 3}, {2, 0, 5}, {-1, 1, 7}};
  const auto c = sample_smooth_curve(p, kPerLeg);
  ASSERT_EQ(c.size(), 1 + 3u * kPerLeg);
  for (std::size_t k = 0; k < p.size(); ++k) EXPECT_EQ(c[k * kPerLeg], p[k]) << k;
}

TEST(SmoothCurve, PointsInALineGiveThatLine) {
  const std::vector<glm::dvec3> p = {{0, 0, 0}, {0, 1, 2}, {0, 3, 6}, {0, 4, 8}};
  for (const glm::dvec3& q : sample_smooth_curve(p, kPerLeg)) {
    EXPECT_NEAR(q.x, 0.0, 1e-12);
    EXPECT_NEAR(q.y, 0.5 * q.z, 1e-12);
  }
}

TEST(SmoothCurve, CurvatureIsContinuousThroughAWaypoint) {
  // Points on a circle of radius 3, 15° apart: inside, the curve's radius is
  // about 3 m, and either side of a waypoint it is the same.
  std::vector<glm::dvec3> p;
  for (int deg = 0; deg <= 180; deg += 15) {
    const double a = deg * 3.141592653589793 / 180;
    p.push_back({3 - 3 * std::cos(a), 0, 3 * std::sin(a)});
  }
  const auto c = sample_smooth_curve(p, kPerLeg);
  const std::size_t knot = 6 * kPerLeg;  // the 90° point, in the middle
  const double before = curvature_at(c, knot - 1), after = curvature_at(c, knot + 1);
  EXPECT_NEAR(1 / before, 3.0, 0.03);
  EXPECT_NEAR(before, after, 0.01 * before);
}

}  // namespace
}  // namespace papilio::plan
