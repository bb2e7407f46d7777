#include "tools/butterfly_mesh.h"

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "tools/wing_pattern.h"

namespace papilio::tools {
namespace {

void add_triangle(scene::Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// Area-weighted vertex normals from the faces.
void smooth_normals(scene::Mesh& mesh) {
  std::vector<glm::vec3> sum(mesh.vertices.size(), glm::vec3(0.0f));
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
    const glm::vec3 n = glm::cross(mesh.vertices[b].position - mesh.vertices[a].position,
                                   mesh.vertices[c].position - mesh.vertices[a].position);
    sum[a] += n;
    sum[b] += n;
    sum[c] += n;
  }
  for (std::size_t i = 0; i < sum.size(); ++i) {
    const float len = glm::length(sum[i]);
    mesh.vertices[i].normal = len > 0.0f ? sum[i] / len : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

}  // namespace

scene::Mesh make_tube(const std::string& name, const std::vector<TubeSection>& sections,
                      int segments, int material) {
  scene::Mesh mesh;
  mesh.name = name;
  mesh.material = material;
  const int n = static_cast<int>(sections.size());
  const auto tangent_at = [&](int i) {
    const glm::vec3 d = sections[static_cast<std::size_t>(std::min(i + 1, n - 1))].centre -
                        sections[static_cast<std::size_t>(std::max(i - 1, 0))].centre;
    return glm::normalize(d);
  };
  const auto ring_vertex = [&](std::uint32_t ring, int j) {
    return 1u + ring * static_cast<std::uint32_t>(segments) +
           static_cast<std::uint32_t>(j % segments);
  };
  // Pole at the start, rings, pole at the end.
  mesh.vertices.push_back({sections.front().centre, {}, {0.5f, 0.0f}});
  for (int i = 0; i < n; ++i) {
    const glm::vec3 t = tangent_at(i);
    glm::vec3 side = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), t);
    side = glm::length(side) > 1e-6f ? glm::normalize(side) : glm::vec3(1.0f, 0.0f, 0.0f);
    const glm::vec3 up = glm::cross(t, side);
    const TubeSection& s = sections[static_cast<std::size_t>(i)];
    for (int j = 0; j < segments; ++j) {
      const float a = 2.0f * std::numbers::pi_v<float> * float(j) / float(segments);
      const glm::vec3 p =
          s.centre + s.radius_side_m * std::cos(a) * side + s.radius_up_m * std::sin(a) * up;
      mesh.vertices.push_back({p, {}, {float(j) / float(segments), float(i) / float(n - 1)}});
    }
  }
  mesh.vertices.push_back({sections.back().centre, {}, {0.5f, 1.0f}});
  const auto last_pole = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  for (int j = 0; j < segments; ++j) {
    add_triangle(mesh, 0, ring_vertex(0, j + 1), ring_vertex(0, j));
    for (int i = 0; i + 1 < n; ++i) {
      const auto r = static_cast<std::uint32_t>(i);
      add_triangle(mesh, ring_vertex(r, j), ring_vertex(r, j + 1), ring_vertex(r + 1, j + 1));
      add_triangle(mesh, ring_vertex(r, j), ring_vertex(r + 1, j + 1), ring_vertex(r + 1, j));
    }
    const auto r = static_cast<std::uint32_t>(n - 1);
    add_triangle(mesh, ring_vertex(r, j), ring_vertex(r, j + 1), last_pole);
  }
  smooth_normals(mesh);
  return mesh;
}

scene::Mesh make_ellipsoid(const std::string& name, glm::vec3 radii_m, int rings, int segments,
                           int material) {
  std::vector<TubeSection> sections;
  for (int i = 0; i < rings; ++i) {
    // Sections at the ring latitudes, poles excluded (make_tube adds them).
    const float phi = std::numbers::pi_v<float> * float(i + 1) / float(rings + 1);
    const float z = -radii_m.z * std::cos(phi);
    const float r = std::sin(phi);
    sections.push_back({{0.0f, 0.0f, z}, radii_m.x * r, radii_m.y * r});
  }
  scene::Mesh mesh = make_tube(name, sections, segments, material);
  mesh.vertices.front().position = {0.0f, 0.0f, -radii_m.z};
  mesh.vertices.back().position = {0.0f, 0.0f, radii_m.z};
  smooth_normals(mesh);
  return mesh;
}

scene::Mesh make_wing(const std::string& name, float wing_length_m, float side, int cells_x,
                      int cells_z, int material) {
  scene::Mesh mesh;
  mesh.name = name;
  mesh.material = material;
  const double z_span = kWingZTop - kWingZBottom;
  // A cell is kept when any sample inside it (or on its border) lies on the wing.
  const auto cell_on_wing = [&](int cx, int cz) {
    constexpr int kSamples = 12;
    for (int a = 0; a <= kSamples; ++a) {
      for (int b = 0; b <= kSamples; ++b) {
        const double u = (cx + double(a) / kSamples) / cells_x;
        const double v = (cz + double(b) / kSamples) / cells_z;
        if (inside_wing({u, kWingZTop - v * z_span})) return true;
      }
    }
    return false;
  };
  std::map<std::pair<int, int>, std::uint32_t> vertex_of;  // grid corner -> vertex, shared by cells
  const auto corner = [&](int gx, int gz) {
    const auto [it, inserted] =
        vertex_of.try_emplace({gx, gz}, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (inserted) {
      const float u = float(gx) / float(cells_x);
      const float v = float(gz) / float(cells_z);
      const float z = float(kWingZTop - double(v) * z_span) * wing_length_m;
      mesh.vertices.push_back({{side * u * wing_length_m, 0.0f, z}, {0.0f, 1.0f, 0.0f}, {u, v}});
    }
    return it->second;
  };
  for (int cz = 0; cz < cells_z; ++cz) {
    for (int cx = 0; cx < cells_x; ++cx) {
      if (!cell_on_wing(cx, cz)) continue;
      const std::uint32_t a = corner(cx, cz), b = corner(cx + 1, cz), c = corner(cx + 1, cz + 1),
                          d = corner(cx, cz + 1);
      // a-b runs outward, a-d backward: (a, c, d) faces +Y on the left wing; mirroring to -X flips
      // it.
      if (side > 0.0f) {
        add_triangle(mesh, a, c, d);
        add_triangle(mesh, a, b, c);
      } else {
        add_triangle(mesh, a, d, c);
        add_triangle(mesh, a, c, b);
      }
    }
  }
  return mesh;
}

}  // namespace papilio::tools
