#include "plan/smooth_curve.h"

#include <algorithm>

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
    // Eliminate the sub-diagonal h0 against row i - 1.
    const double lower = i == 1 ? 0.0 : h0;
    const double d = 2 * (h0 + h1) - lower * upper[i - 1];
    upper[i] = h1 / d;
    rhs[i] = (r - lower * rhs[i - 1]) / d;
  }
  for (std::size_t i = n - 2; i >= 1; --i) m[i] = rhs[i] - upper[i] * m[i + 1];
  return m;
}

}  // namespace

std::vector<glm::dvec3> sample_smooth_curve(const std::vector<glm::dvec3>& p, int samples_per_leg) {
  std::vector<glm::dvec3> out;
  if (p.empty()) return out;
  out.push_back(p[0]);
  std::vector<double> t(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i)
    t[i] = t[i - 1] + std::max(glm::length(p[i] - p[i - 1]), 1e-9);
  const std::vector<glm::dvec3> m = second_derivatives(t, p);
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double h = t[i + 1] - t[i];
    for (int j = 1; j <= samples_per_leg; ++j) {
      if (j == samples_per_leg) {
        out.push_back(p[i + 1]);  // exactly the waypoint
        continue;
      }
      const double b = static_cast<double>(j) / samples_per_leg, a = 1 - b;
      out.push_back(a * p[i] + b * p[i + 1] +
                    ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * (h * h / 6.0));
    }
  }
  return out;
}

}  // namespace papilio::plan
