#include "plan/smooth_curve.h"

#include <algorithm>
#include <stdexcept>

namespace papilio::plan {
namespace {

// Second derivatives of the natural cubic spline through (t_i, p_i): the
// tridiagonal system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1}
// = 6 (slope_i - slope_{i-1}), M_0 = M_n = 0, solved by the Thomas algorithm.
std::vector<glm::dvec3> second_derivatives(const std::vector<double>& t,
                                           const std::vector<glm::dvec3>& p) {
  const std::size_t n = p.size();
  std::vector<glm::dvec3> m(n, glm::dvec3(0.0));
  if (n < 3) return m;
  std::vector<double> upper(n, 0.0);
  std::vector<glm::dvec3> rhs(n, glm::dvec3(0.0));
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const glm::dvec3 r = 6.0 * ((p[i + 1] - p[i]) / h1 - (p[i] - p[i - 1]) / h0);
    const double lower = i == 1 ? 0.0 : h0;  // M_0 = 0 has no column
    const double d = 2 * (h0 + h1) - lower * upper[i - 1];
    upper[i] = h1 / d;
    rhs[i] = (r - lower * rhs[i - 1]) / d;
  }
  for (std::size_t i = n - 2; i >= 1; --i) m[i] = rhs[i] - upper[i] * m[i + 1];
  return m;
}

}  // namespace

CubicSpline::CubicSpline(std::vector<double> knots, std::vector<glm::dvec3> points)
    : knot_(std::move(knots)), point_(std::move(points)) {
  if (knot_.size() != point_.size() || knot_.size() < 2)
    throw std::invalid_argument("CubicSpline: as many knots as points, at least two");
  second_ = second_derivatives(knot_, point_);
}

glm::dvec3 CubicSpline::at(double u) const {
  u = std::clamp(u, knot_.front(), knot_.back());
  const auto upper = std::upper_bound(knot_.begin(), knot_.end(), u);
  const std::size_t i =
      std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(upper - knot_.begin(), 1) - 1),
               knot_.size() - 2);
  const double h = knot_[i + 1] - knot_[i];
  const double b = (u - knot_[i]) / h, a = 1 - b;
  if (b == 0) return point_[i];
  if (b == 1) return point_[i + 1];
  return a * point_[i] + b * point_[i + 1] +
         ((a * a * a - a) * second_[i] + (b * b * b - b) * second_[i + 1]) * (h * h / 6.0);
}

std::vector<glm::dvec3> sample_smooth_curve(const std::vector<glm::dvec3>& p, int samples_per_leg) {
  if (p.size() < 2) return p;
  std::vector<double> t(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i)
    t[i] = t[i - 1] + std::max(glm::length(p[i] - p[i - 1]), 1e-9);
  const CubicSpline spline(t, p);
  std::vector<glm::dvec3> out{p[0]};
  for (std::size_t i = 0; i + 1 < p.size(); ++i)
    for (int j = 1; j <= samples_per_leg; ++j)
      out.push_back(j == samples_per_leg
                        ? p[i + 1]  // exactly the waypoint
                        : spline.at(t[i] + (t[i + 1] - t[i]) * j / samples_per_leg));
  return out;
}

}  // namespace papilio::plan
