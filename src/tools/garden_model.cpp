#include "tools/garden_model.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "base/input_error.h"

namespace papilio::tools {
namespace {

constexpr float kPi = 3.14159265358979f;

// The flower bed (garden_model.h) and what stands in it.
constexpr float kBedHalfWidthM = 1.5f, kBedStartM = 0.8f, kBedEndM = 9.5f;
const glm::vec3 kStoneAtM{-0.9f, 0.0f, 3.6f};
constexpr float kStoneRadiusM = 0.22f;
constexpr float kFenceZM = 6.8f, kFenceHeightM = 0.5f, kFenceGapHalfM = 0.18f;

enum Material {
  stem,
  leaf,
  petal_pink,
  petal_yellow,
  petal_white,
  petal_violet,
  centre,
  stone,
  wood,
  soil,
  material_count
};

// splitmix64: the same stream on every compiler (std's distributions are not).
struct Stream {
  std::uint64_t state;
  double uniform(double lo, double hi) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return lo + (hi - lo) * static_cast<double>(z >> 11) / 9007199254740992.0;
  }
  float uniformf(double lo, double hi) { return static_cast<float>(uniform(lo, hi)); }
};

struct MeshBuilder {
  scene::Mesh mesh;
  MeshBuilder(const std::string& name, int material) {
    mesh.name = name;
    mesh.material = material;
  }
  std::uint32_t vertex(const glm::vec3& p, const glm::vec3& n, const glm::vec2& uv = {0, 0}) {
    mesh.vertices.push_back({p, glm::normalize(n), uv});
    return static_cast<std::uint32_t>(mesh.vertices.size() - 1);
  }
  // Counter-clockwise seen from where the normals point.
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh.indices.insert(mesh.indices.end(), {a, b, c});
  }
  // A flat quad from `base` along `length` (v from 1 at the base to 0 at the
  // tip: the texture's top row is the tip), `half_width` to either side.
  void quad(const glm::vec3& base, const glm::vec3& length, const glm::vec3& half_width) {
    const glm::vec3 n = glm::cross(half_width, length);
    const std::uint32_t a = vertex(base - half_width, n, {0, 1});
    const std::uint32_t b = vertex(base + half_width, n, {1, 1});
    const std::uint32_t c = vertex(base + length + half_width, n, {1, 0});
    const std::uint32_t d = vertex(base + length - half_width, n, {0, 0});
    triangle(a, b, c);
    triangle(a, c, d);
  }
  // An axis-aligned box with a normal per face.
  void box(const glm::vec3& lo, const glm::vec3& hi) {
    for (int axis = 0; axis < 3; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
        glm::vec3 n(0.0f);
        n[axis] = static_cast<float>(sign);
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::uint32_t corner[4];
        for (int k = 0; k < 4; ++k) {
          glm::vec3 p;
          p[axis] = sign > 0 ? hi[axis] : lo[axis];
          p[u] = k == 1 || k == 2 ? hi[u] : lo[u];
          p[v] = k >= 2 ? hi[v] : lo[v];
          corner[k] = vertex(p, n);
        }
        // (u, v) is right-handed about +axis: counter-clockwise seen from +axis.
        if (sign > 0) {
          triangle(corner[0], corner[1], corner[2]);
          triangle(corner[0], corner[2], corner[3]);
        } else {
          triangle(corner[0], corner[2], corner[1]);
          triangle(corner[0], corner[3], corner[2]);
        }
      }
  }
  // A tube from `a` to `b`, smooth round its `sides`.
  void tube(const glm::vec3& a, const glm::vec3& b, float radius_m, int sides) {
    const glm::vec3 axis = glm::normalize(b - a);
    const glm::vec3 side = glm::normalize(
        glm::cross(axis, std::fabs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1)));
    const glm::vec3 other = glm::cross(axis, side);
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int k = 0; k < sides; ++k) {
      const float angle = 2.0f * kPi * static_cast<float>(k) / static_cast<float>(sides);
      const glm::vec3 n = std::cos(angle) * side + std::sin(angle) * other;
      vertex(a + radius_m * n, n);
      vertex(b + radius_m * n, n);
    }
    for (int k = 0; k < sides; ++k) {
      const std::uint32_t i = first + 2 * static_cast<std::uint32_t>(k);
      const std::uint32_t j = first + 2 * static_cast<std::uint32_t>((k + 1) % sides);
      triangle(i, j, i + 1);
      triangle(j, j + 1, i + 1);
    }
  }
};

scene::ModelNode node(const std::string& name, std::vector<int> meshes) {
  scene::ModelNode n;
  n.name = name;
  n.meshes = std::move(meshes);
  return n;
}

int add_mesh(scene::Model& model, MeshBuilder&& builder) {
  model.meshes.push_back(std::move(builder.mesh));
  return static_cast<int>(model.meshes.size()) - 1;
}

// A texture of `size` px whose alpha cuts out a shape: `inside(u, v)` in
// [0,1]^2 (v down from the top row), coloured by `color(u, v)`.
template <typename Inside, typename Color>
Image cut_out_texture(int size, Inside inside, Color color) {
  Image image;
  image.width = image.height = size;
  image.rgba.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 4u);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(size);
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(size);
      const glm::vec3 c = glm::clamp(color(u, v), 0.0f, 1.0f) * 255.0f;
      std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * size + x) * 4u];
      p[0] = static_cast<std::uint8_t>(std::lround(c.r));
      p[1] = static_cast<std::uint8_t>(std::lround(c.g));
      p[2] = static_cast<std::uint8_t>(std::lround(c.b));
      p[3] = inside(u, v) ? 255 : 0;
    }
  return image;
}

// A leaf: pointed at both ends (v = 0 the tip, v = 1 the stalk), a pale midrib
// and side veins. sRGB bytes.
Image leaf_texture(int size) {
  return cut_out_texture(
      size,
      [](float u, float v) {
        return std::fabs(u - 0.5f) < 0.48f * std::pow(std::sin(kPi * v), 0.8f);
      },
      [](float u, float v) {
        const float across = std::fabs(u - 0.5f);
        const float vein = across < 0.025f                                                   ? 1.0f
                           : std::fabs(std::fmod(v + 1.5f * across, 0.16f) - 0.08f) < 0.012f ? 0.5f
                                                                                             : 0.0f;
        const glm::vec3 green(0.22f, 0.45f, 0.13f), pale(0.50f, 0.66f, 0.30f);
        return glm::mix(green * (0.85f + 0.3f * across), pale, vein);
      });
}

// A petal: rounded at the tip (v = 0), narrowing to its base; near white so
// each flower's base colour tints it, with faint lengthwise lines.
Image petal_texture(int size) {
  return cut_out_texture(
      size,
      [](float u, float v) {
        const float half =
            0.48f * std::sqrt(std::max(0.0f, 1.0f - (v - 0.35f) * (v - 0.35f) / (0.65f * 0.65f)));
        return v > 0.02f && std::fabs(u - 0.5f) < half;
      },
      [](float u, float v) {
        const float lines = 0.93f + 0.07f * std::cos(u * 2.0f * kPi * 7.0f);
        return glm::vec3((0.78f + 0.22f * (1.0f - v)) * lines);
      });
}

std::vector<scene::Material> materials() {
  std::vector<scene::Material> m(material_count);
  auto set = [&m](Material i, const char* name, glm::vec3 linear) {
    m[i].name = name;
    m[i].base_color = glm::vec4(linear, 1.0f);
  };
  set(stem, "stem", {0.12f, 0.30f, 0.06f});
  set(leaf, "leaf", {1.0f, 1.0f, 1.0f});
  set(petal_pink, "petal_pink", {0.92f, 0.30f, 0.50f});
  set(petal_yellow, "petal_yellow", {0.98f, 0.76f, 0.12f});
  set(petal_white, "petal_white", {0.92f, 0.92f, 0.88f});
  set(petal_violet, "petal_violet", {0.50f, 0.30f, 0.88f});
  set(centre, "flower_centre", {0.80f, 0.50f, 0.04f});
  set(stone, "stone", {0.20f, 0.19f, 0.17f});
  set(wood, "fence_wood", {0.38f, 0.24f, 0.12f});
  set(soil, "soil", {0.14f, 0.09f, 0.05f});
  m[leaf].texture = 0;
  for (Material p : {petal_pink, petal_yellow, petal_white, petal_violet}) m[p].texture = 1;
  for (Material cut : {leaf, petal_pink, petal_yellow, petal_white, petal_violet}) {
    m[cut].double_sided = true;
    m[cut].alpha_cutoff = 0.5f;
  }
  m[centre].double_sided = true;
  return m;
}

// One flower: a stem from (x, 0, z) to its head, two leaves, a centre and
// petals opening up round the head's facing.
void add_flower(scene::Model& model, const std::string& name, const glm::vec3& root,
                const glm::vec3& head, int colour, Stream& random) {
  const glm::vec3 up(0, 1, 0);
  MeshBuilder stem_mesh(name + "_stem", stem);
  stem_mesh.tube(root, head, 0.004f, 6);
  MeshBuilder leaves(name + "_leaves", leaf);
  const float turn = random.uniformf(0, 2 * kPi);
  for (int k = 0; k < 2; ++k) {
    const float height = k == 0 ? 0.3f : 0.5f;
    const glm::vec3 at = glm::mix(root, head, height);
    const float a = turn + kPi * static_cast<float>(k);
    const glm::vec3 out(std::cos(a), 0.0f, std::sin(a));
    const float length = random.uniformf(0.09, 0.13);
    const glm::vec3 along = length * glm::normalize(out * std::cos(0.7f) + up * std::sin(0.7f));
    const glm::vec3 half = 0.02f * glm::normalize(glm::cross(up, out));
    leaves.quad(at, along, half);
  }
  const glm::vec3 facing = glm::normalize(up + 1.5f * (head - root - up * (head.y - root.y)));
  const glm::vec3 side = glm::normalize(glm::cross(facing, glm::vec3(0, 0, 1)));
  const glm::vec3 other = glm::cross(facing, side);
  MeshBuilder disc(name + "_centre", centre);
  const std::uint32_t apex = disc.vertex(head + 0.01f * facing, facing);
  const int ring = 8;
  for (int k = 0; k < ring; ++k) {
    const float a = 2 * kPi * static_cast<float>(k) / ring;
    const glm::vec3 out = std::cos(a) * side + std::sin(a) * other;
    disc.vertex(head + 0.013f * out, facing + 0.8f * out);
  }
  for (int k = 0; k < ring; ++k)
    disc.triangle(apex, apex + 1 + static_cast<std::uint32_t>(k),
                  apex + 1 + static_cast<std::uint32_t>((k + 1) % ring));
  MeshBuilder petals(name + "_petals", petal_pink + colour);
  const int count = 6 + static_cast<int>(random.uniform(0, 5));
  const float length = random.uniformf(0.04, 0.07);
  const float open = random.uniformf(0.2, 0.5);  // radians the petals rise over the head's plane
  for (int k = 0; k < count; ++k) {
    const float a = 2 * kPi * static_cast<float>(k) / static_cast<float>(count);
    const glm::vec3 out = std::cos(a) * side + std::sin(a) * other;
    const glm::vec3 along = glm::normalize(out * std::cos(open) + facing * std::sin(open));
    const glm::vec3 half = 0.25f * length * glm::normalize(glm::cross(facing, out));
    petals.quad(head + 0.006f * along, length * along, half);
  }
  std::vector<int> meshes;
  for (MeshBuilder* b : {&stem_mesh, &leaves, &disc, &petals})
    meshes.push_back(add_mesh(model, std::move(*b)));
  model.nodes.push_back(node(name, meshes));
}

// A squashed icosphere (two subdivisions), dented by a few bumps.
void add_stone(scene::Model& model) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<glm::vec3> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::uint32_t> f = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                  1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                  3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                  4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
  for (glm::vec3& v : p) v = glm::normalize(v);
  for (int level = 0; level < 2; ++level) {
    std::vector<std::uint32_t> next;
    for (std::size_t i = 0; i < f.size(); i += 3) {
      std::uint32_t mid[3];
      for (int e = 0; e < 3; ++e) {
        p.push_back(glm::normalize(p[f[i + e]] + p[f[i + (e + 1) % 3]]));
        mid[e] = static_cast<std::uint32_t>(p.size() - 1);
      }
      next.insert(next.end(), {f[i], mid[0], mid[2], mid[0], f[i + 1], mid[1], mid[2], mid[1],
                               f[i + 2], mid[0], mid[1], mid[2]});
    }
    f = std::move(next);
  }
  MeshBuilder mesh("stone", stone);
  const glm::vec3 scale(kStoneRadiusM, 0.55f * kStoneRadiusM, 0.8f * kStoneRadiusM);
  for (const glm::vec3& d : p) {
    const float dent = 1.0f + 0.07f * std::sin(5.0f * d.x + 1.0f) * std::cos(4.0f * d.z - 0.5f);
    // Sunk a little into the soil; the normal of the scaled ball is d / scale.
    mesh.vertex(kStoneAtM + glm::vec3(0, 0.6f * scale.y, 0) + dent * d * scale, d / scale);
  }
  // Midpoints are pushed once per triangle (not shared): a faceted seam
  // would show, so each vertex keeps the smooth normal of its direction.
  mesh.mesh.indices = f;
  model.nodes.push_back(node("stone", {add_mesh(model, std::move(mesh))}));
}

void add_fence(scene::Model& model) {
  MeshBuilder mesh("fence", wood);
  const float post = 0.02f, rail_z = 0.01f, rail_h = 0.025f;
  for (float x : {-1.5f, -1.0f, -0.5f, -kFenceGapHalfM, kFenceGapHalfM, 0.5f, 1.0f, 1.5f})
    mesh.box({x - post, 0.0f, kFenceZM - post}, {x + post, kFenceHeightM, kFenceZM + post});
  for (float y : {0.18f, 0.40f}) {
    mesh.box({-1.5f, y - rail_h, kFenceZM - rail_z},
             {-kFenceGapHalfM, y + rail_h, kFenceZM + rail_z});
    mesh.box({kFenceGapHalfM, y - rail_h, kFenceZM - rail_z},
             {1.5f, y + rail_h, kFenceZM + rail_z});
  }
  model.nodes.push_back(node("fence", {add_mesh(model, std::move(mesh))}));
}

void add_bed(scene::Model& model) {
  MeshBuilder mesh("bed", soil);
  const glm::vec3 base(0.0f, 0.002f, kBedStartM);
  mesh.quad(base, glm::vec3(0, 0, kBedEndM - kBedStartM), glm::vec3(-kBedHalfWidthM, 0, 0));
  model.nodes.push_back(node("bed", {add_mesh(model, std::move(mesh))}));
}

}  // namespace

scene::Model make_garden_model(const GardenOptions& options) {
  if (options.flowers < 1 || options.flowers > 200)
    throw InputError("--flowers " + std::to_string(options.flowers) + " is not allowed; 1..200");
  if (options.texture_size_px < 8 || options.texture_size_px > 1024)
    throw InputError("texture size " + std::to_string(options.texture_size_px) +
                     " px is not allowed; 8..1024");
  scene::Model model;
  model.textures = {leaf_texture(options.texture_size_px), petal_texture(options.texture_size_px)};
  model.materials = materials();
  add_bed(model);
  Stream random{options.seed};
  std::vector<glm::vec3> roots;
  for (int tries = 0; static_cast<int>(roots.size()) < options.flowers && tries < 10000; ++tries) {
    const glm::vec3 at(random.uniformf(-kBedHalfWidthM + 0.15, kBedHalfWidthM - 0.15), 0.0f,
                       random.uniformf(kBedStartM + 0.2, kBedEndM - 0.2));
    const bool crowded = std::any_of(roots.begin(), roots.end(), [&](const glm::vec3& r) {
      return glm::distance(r, at) < 0.35f;
    });
    if (crowded || glm::distance(at, kStoneAtM) < kStoneRadiusM + 0.2f ||
        std::fabs(at.z - kFenceZM) < 0.25f)
      continue;
    roots.push_back(at);
  }
  for (std::size_t i = 0; i < roots.size(); ++i) {
    const float height = random.uniformf(0.3, 0.85);
    const glm::vec3 lean(random.uniformf(-0.06, 0.06), 0.0f, random.uniformf(-0.06, 0.06));
    const std::string name = (i + 1 < 10 ? "flower_0" : "flower_") + std::to_string(i + 1);
    add_flower(model, name, roots[i], roots[i] + lean + glm::vec3(0, height, 0),
               static_cast<int>(i % 4), random);
  }
  add_stone(model);
  add_fence(model);
  return model;
}

}  // namespace papilio::tools
