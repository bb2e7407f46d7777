#include "render/model/flat_stand_in.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

namespace papilio::render::detail {
namespace {

constexpr double kFlatness = 1e-3;     // of the outline's size
constexpr double kUvTolerance = 1e-3;  // in UV units
constexpr double kNormalTolerance = 1e-2;
constexpr double kOutlineSlackTexels = 1.5;
constexpr int kMaxMaskSide = 4096;    // texels a side checked at most
constexpr double kMaxMaskWork = 3e7;  // texel tests at most (~0.1 s)

// The plane's frame: origin, two in-plane axes along the outline's spread, normal.
struct PlaneFrame {
  glm::dvec3 origin{0.0}, u{0.0}, v{0.0}, n{0.0};
};

std::optional<PlaneFrame> plane_of(const scene::Mesh& mesh) {
  glm::dvec3 area_normal(0.0);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position;
    const glm::dvec3 b = mesh.vertices[mesh.indices[t + 1]].position;
    const glm::dvec3 c = mesh.vertices[mesh.indices[t + 2]].position;
    glm::dvec3 cross = glm::cross(b - a, c - a);
    // One consistent side: a double-sided sheet may wind either way.
    if (glm::dot(cross, area_normal) < 0) cross = -cross;
    area_normal += cross;
  }
  const double len = glm::length(area_normal);
  if (!(len > 0) || !std::isfinite(len)) return std::nullopt;
  PlaneFrame f;
  f.n = area_normal / len;
  for (const scene::Vertex& v : mesh.vertices) f.origin += glm::dvec3(v.position);
  f.origin /= static_cast<double>(mesh.vertices.size());
  const glm::dvec3 seed = std::abs(f.n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 e1 = glm::normalize(glm::cross(f.n, seed));
  const glm::dvec3 e2 = glm::cross(f.n, e1);
  // The in-plane spread's principal axis, so the box hugs the outline.
  double sxx = 0, sxy = 0, syy = 0;
  for (const scene::Vertex& v : mesh.vertices) {
    const glm::dvec3 d = glm::dvec3(v.position) - f.origin;
    const double x = glm::dot(d, e1), y = glm::dot(d, e2);
    sxx += x * x;
    sxy += x * y;
    syy += y * y;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  f.u = std::cos(angle) * e1 + std::sin(angle) * e2;
  f.v = glm::cross(f.n, f.u);
  return f;
}

// Coefficients c with value ≈ c.x a + c.y b + c.z, and the largest residual.
glm::dvec3 fit(const std::vector<glm::dvec2>& ab, const std::vector<double>& value,
               const glm::dmat3& inverse_normal, double& residual) {
  glm::dvec3 rhs(0.0);
  for (std::size_t i = 0; i < ab.size(); ++i) rhs += value[i] * glm::dvec3(ab[i], 1.0);
  const glm::dvec3 c = inverse_normal * rhs;
  for (std::size_t i = 0; i < ab.size(); ++i) {
    const double r = std::abs(glm::dot(c, glm::dvec3(ab[i], 1.0)) - value[i]);
    if (!(r <= residual)) residual = std::isfinite(r) ? r : INFINITY;  // NaN: never a fit
  }
  return c;
}

// Twice the signed area of (a, b, p).
double edge(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

// Whether the alpha keeps no texel of the quad (UV corners q[0..3], as a
// parallelogram q0 + s (q1 - q0) + t (q2 - q0)) farther than the slack outside
// the mesh's triangles, in texel space.
bool alpha_cuts_to_outline(const scene::Mesh& mesh, const scene::Material& material,
                           const Image& texture, const glm::dvec2 q[3]) {
  const int w = texture.width, h = texture.height;
  if (w <= 0 || h <= 0 || w > kMaxMaskSide || h > kMaxMaskSide) return false;
  auto to_texel = [&](const glm::vec2& uv) { return glm::dvec2(uv.x * w, uv.y * h); };
  const glm::dvec2 p0 = glm::dvec2(q[0].x * w, q[0].y * h);
  const glm::dvec2 ds = glm::dvec2(q[1].x * w, q[1].y * h) - p0;
  const glm::dvec2 dt = glm::dvec2(q[2].x * w, q[2].y * h) - p0;
  const glm::dvec2 lo = glm::min(glm::min(p0, p0 + ds), glm::min(p0 + dt, p0 + ds + dt));
  const glm::dvec2 hi = glm::max(glm::max(p0, p0 + ds), glm::max(p0 + dt, p0 + ds + dt));
  const double det = ds.x * dt.y - ds.y * dt.x;
  if (!(std::abs(det) > 0)) return false;
  // Checked in double before any cast: the quad stays within a texture or two.
  if (!(lo.x >= -2.0 * w && lo.y >= -2.0 * h && hi.x <= 3.0 * w && hi.y <= 3.0 * h)) return false;
  // The box over the quad's texels, as a mask of "inside some triangle (with slack)".
  const int x0 = static_cast<int>(std::floor(lo.x)) - 2,
            y0 = static_cast<int>(std::floor(lo.y)) - 2;
  const int bw = static_cast<int>(std::ceil(hi.x)) + 2 - x0,
            bh = static_cast<int>(std::ceil(hi.y)) + 2 - y0;
  if (bw <= 0 || bh <= 0 || bw > kMaxMaskSide + 4 || bh > kMaxMaskSide + 4) return false;
  // The triangles' boxes are scanned: slivers over a large texture could cost
  // billions of tests, so past a budget there is no stand-in.
  double work = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec2 a = to_texel(mesh.vertices[mesh.indices[t]].uv);
    const glm::dvec2 b = to_texel(mesh.vertices[mesh.indices[t + 1]].uv);
    const glm::dvec2 c = to_texel(mesh.vertices[mesh.indices[t + 2]].uv);
    const glm::dvec2 box = glm::max(glm::max(a, b), c) - glm::min(glm::min(a, b), c) + 4.0;
    work += box.x * box.y;
    if (!(work <= kMaxMaskWork)) return false;
  }
  std::vector<unsigned char> inside(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh), 0);
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    glm::dvec2 a = to_texel(mesh.vertices[mesh.indices[t]].uv);
    glm::dvec2 b = to_texel(mesh.vertices[mesh.indices[t + 1]].uv);
    const glm::dvec2 c = to_texel(mesh.vertices[mesh.indices[t + 2]].uv);
    if (edge(a, b, c) < 0) std::swap(a, b);
    const double ab = glm::length(b - a), bc = glm::length(c - b), ca = glm::length(a - c);
    if (!(ab > 0 && bc > 0 && ca > 0)) continue;
    // Within the mask (the quad is the UVs' box, so this clamps nothing real).
    const glm::dvec2 tlo = glm::clamp(glm::min(glm::min(a, b), c) - kOutlineSlackTexels,
                                      glm::dvec2(x0, y0), glm::dvec2(x0 + bw, y0 + bh));
    const glm::dvec2 thi = glm::clamp(glm::max(glm::max(a, b), c) + kOutlineSlackTexels,
                                      glm::dvec2(x0, y0), glm::dvec2(x0 + bw, y0 + bh));
    for (int y = std::max(0, static_cast<int>(std::floor(tlo.y)) - y0);
         y < std::min(bh, static_cast<int>(std::ceil(thi.y)) - y0 + 1); ++y)
      for (int x = std::max(0, static_cast<int>(std::floor(tlo.x)) - x0);
           x < std::min(bw, static_cast<int>(std::ceil(thi.x)) - x0 + 1); ++x) {
        const glm::dvec2 p(x0 + x + 0.5, y0 + y + 0.5);
        // Each edge's signed distance, pushed out by the slack.
        if (edge(a, b, p) / ab >= -kOutlineSlackTexels &&
            edge(b, c, p) / bc >= -kOutlineSlackTexels &&
            edge(c, a, p) / ca >= -kOutlineSlackTexels)
          inside[static_cast<std::size_t>(y) * static_cast<std::size_t>(bw) +
                 static_cast<std::size_t>(x)] = 1;
      }
  }
  const double cutoff = material.alpha_cutoff;
  for (int y = 0; y < bh; ++y)
    for (int x = 0; x < bw; ++x) {
      const glm::dvec2 p(x0 + x + 0.5, y0 + y + 0.5);
      const glm::dvec2 d = p - p0;
      const double s = (d.x * dt.y - d.y * dt.x) / det, t = (ds.x * d.y - ds.y * d.x) / det;
      if (s < 0 || s > 1 || t < 0 || t > 1) continue;  // outside the quad: never drawn
      if (inside[static_cast<std::size_t>(y) * static_cast<std::size_t>(bw) +
                 static_cast<std::size_t>(x)])
        continue;
      // GL_REPEAT: the texel the quad's UV wraps to.
      const int tx = ((x0 + x) % w + w) % w, ty = ((y0 + y) % h + h) % h;
      const double alpha =
          material.base_color.a *
          texture.rgba[(static_cast<std::size_t>(ty) * static_cast<std::size_t>(w) +
                        static_cast<std::size_t>(tx)) *
                           4 +
                       3] /
          255.0;
      if (alpha >= cutoff) return false;
    }
  return true;
}

}  // namespace

std::optional<scene::Mesh> flat_stand_in(const scene::Mesh& mesh, const scene::Material& material,
                                         const Image* texture) {
  if (texture == nullptr || !(material.alpha_cutoff > 0) || mesh.indices.size() < 6 ||
      mesh.vertices.size() < 4)
    return std::nullopt;
  const std::optional<PlaneFrame> plane = plane_of(mesh);
  if (!plane) return std::nullopt;
  for (const scene::Vertex& v : mesh.vertices)
    if (!std::isfinite(v.position.x + v.position.y + v.position.z + v.uv.x + v.uv.y + v.normal.x +
                       v.normal.y + v.normal.z))
      return std::nullopt;
  std::vector<glm::dvec2> ab;
  ab.reserve(mesh.vertices.size());
  glm::dvec2 lo(1e300), hi(-1e300);
  double off_plane = 0;
  for (const scene::Vertex& v : mesh.vertices) {
    const glm::dvec3 d = glm::dvec3(v.position) - plane->origin;
    ab.emplace_back(glm::dot(d, plane->u), glm::dot(d, plane->v));
    lo = glm::min(lo, ab.back());
    hi = glm::max(hi, ab.back());
    off_plane = std::max(off_plane, std::abs(glm::dot(d, plane->n)));
  }
  const double size = std::max(hi.x - lo.x, hi.y - lo.y);
  if (!(size > 0) || off_plane > kFlatness * size) return std::nullopt;
  // The normal equations of the fit over (a, b, 1), in units of the size.
  glm::dmat3 normal(0.0);
  for (glm::dvec2& p : ab) {
    p /= size;
    const glm::dvec3 q(p, 1.0);
    normal += glm::outerProduct(q, q);
  }
  if (!(std::abs(glm::determinant(normal)) > 1e-12)) return std::nullopt;
  const glm::dmat3 inverse = glm::inverse(normal);
  double uv_residual = 0, normal_residual = 0;
  std::vector<double> value(mesh.vertices.size());
  glm::dvec3 coefficients[5];
  for (int k = 0; k < 5; ++k) {
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      const scene::Vertex& v = mesh.vertices[i];
      value[i] = k < 2 ? v.uv[k] : v.normal[k - 2];
    }
    coefficients[k] = fit(ab, value, inverse, k < 2 ? uv_residual : normal_residual);
  }
  if (uv_residual > kUvTolerance || normal_residual > kNormalTolerance) return std::nullopt;
  // The quad is the UVs' box, so it reads no texel beyond the mesh's own
  // (a box in the plane could reach into a neighbour's part of an atlas):
  // its corners go back into the plane through the fit's inverse.
  const glm::dmat2 to_uv(coefficients[0].x, coefficients[1].x, coefficients[0].y,
                         coefficients[1].y);
  if (!(std::abs(glm::determinant(to_uv)) > 1e-9)) return std::nullopt;
  const glm::dmat2 from_uv = glm::inverse(to_uv);
  const glm::dvec2 uv_offset(coefficients[0].z, coefficients[1].z);
  glm::dvec2 uv_lo(1e300), uv_hi(-1e300);
  for (std::uint32_t i : mesh.indices) {  // the drawn vertices only
    uv_lo = glm::min(uv_lo, glm::dvec2(mesh.vertices[i].uv));
    uv_hi = glm::max(uv_hi, glm::dvec2(mesh.vertices[i].uv));
  }
  scene::Mesh quad;
  quad.name = mesh.name + " (far)";
  quad.material = mesh.material;
  glm::dvec2 uv_corner[4];
  for (int c = 0; c < 4; ++c) {
    uv_corner[c] = glm::dvec2((c & 1) ? uv_hi.x : uv_lo.x, (c & 2) ? uv_hi.y : uv_lo.y);
    const glm::dvec2 p = from_uv * (uv_corner[c] - uv_offset);  // in units of the size
    const glm::dvec3 q(p, 1.0);
    scene::Vertex v;
    v.position = glm::vec3(plane->origin + size * (p.x * plane->u + p.y * plane->v));
    v.uv = glm::vec2(uv_corner[c]);
    v.normal = glm::vec3(glm::dot(coefficients[2], q), glm::dot(coefficients[3], q),
                         glm::dot(coefficients[4], q));
    quad.vertices.push_back(v);
  }
  const glm::dvec2 parallelogram[3] = {uv_corner[0], uv_corner[1], uv_corner[2]};
  if (!alpha_cuts_to_outline(mesh, material, *texture, parallelogram)) return std::nullopt;
  // Wound as the mesh's first triangle with an area, for a single-sided material.
  glm::dvec3 first(0.0);
  for (std::size_t t = 0; t + 2 < mesh.indices.size() && !(glm::length(first) > 0); t += 3) {
    const glm::dvec3 a = mesh.vertices[mesh.indices[t]].position;
    first = glm::cross(glm::dvec3(mesh.vertices[mesh.indices[t + 1]].position) - a,
                       glm::dvec3(mesh.vertices[mesh.indices[t + 2]].position) - a);
  }
  const glm::dvec3 quad_normal =
      glm::cross(glm::dvec3(quad.vertices[1].position - quad.vertices[0].position),
                 glm::dvec3(quad.vertices[2].position - quad.vertices[0].position));
  if (glm::dot(first, plane->n) * glm::dot(quad_normal, plane->n) >= 0)
    quad.indices = {0, 1, 3, 0, 3, 2};
  else
    quad.indices = {0, 3, 1, 0, 2, 3};
  return quad;
}

}  // namespace papilio::render::detail
