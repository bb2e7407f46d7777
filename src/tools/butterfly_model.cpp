#include "tools/butterfly_model.h"

#include <glm/gtc/matrix_transform.hpp>

#include "tools/butterfly_mesh.h"
#include "tools/wing_texture.h"

namespace papilio::tools {
namespace {

enum MaterialIndex : int { kWingMaterial = 0, kBodyMaterial = 1 };

// Body proportions of P. xuthus (metres), scaled with the wing so a smaller
// or larger wing keeps a plausible insect.
struct BodySize {
  explicit BodySize(double wing_length_m) : s(float(wing_length_m / 0.055)) {}
  float s;
  glm::vec3 thorax_radii() const { return s * glm::vec3(0.0024f, 0.0026f, 0.0060f); }
  glm::vec3 head_radii() const { return s * glm::vec3(0.0020f, 0.0019f, 0.0018f); }
  glm::vec3 head_centre() const { return s * glm::vec3(0.0f, 0.0003f, 0.0074f); }
  glm::vec3 hinge() const { return s * glm::vec3(0.0021f, 0.0011f, 0.0012f); }  // left hinge
};

int add_node(scene::Model& model, const std::string& name, int parent, glm::vec3 translation_m,
             int mesh = -1) {
  scene::ModelNode node;
  node.name = name;
  node.parent = parent;
  node.local_transform = glm::translate(glm::mat4(1.0f), translation_m);
  if (mesh >= 0) node.meshes.push_back(mesh);
  model.nodes.push_back(node);
  return static_cast<int>(model.nodes.size() - 1);
}

int add_mesh(scene::Model& model, scene::Mesh mesh) {
  model.meshes.push_back(std::move(mesh));
  return static_cast<int>(model.meshes.size() - 1);
}

// Abdomen: a slender tube from behind the thorax, drooping slightly toward the tip.
scene::Mesh make_abdomen(float s) {
  std::vector<TubeSection> sections;
  constexpr int kSections = 9;
  for (int i = 0; i < kSections; ++i) {
    const float t = float(i) / float(kSections - 1);
    const float z = -0.0045f - 0.0195f * t;
    const float y = -0.0018f * t * t;
    const float r = 0.0019f * (1.0f - 0.75f * t * t) * (i == 0 ? 0.8f : 1.0f);
    sections.push_back({s * glm::vec3(0.0f, y, z), s * r, s * r * 1.1f});
  }
  return make_tube("abdomen", sections, 10, kBodyMaterial);
}

// Antenna: a thin shaft ending in a club, from the top of the head forward and outward.
scene::Mesh make_antenna(const std::string& name, float s, float side) {
  const glm::vec3 base(side * 0.0007f, 0.0012f, 0.0082f);
  const glm::vec3 tip(side * 0.0068f, 0.0062f, 0.0255f);
  std::vector<TubeSection> sections;
  constexpr int kSections = 8;
  for (int i = 0; i < kSections; ++i) {
    const float t = float(i) / float(kSections - 1);
    const float club = t > 0.8f ? 0.00045f * std::sin((t - 0.8f) / 0.2f * 2.6f) : 0.0f;
    const float r = 0.00016f + club;
    sections.push_back({s * glm::mix(base, tip, t), s * r, s * r});
  }
  return make_tube(name, sections, 6, kBodyMaterial);
}

}  // namespace

scene::Model make_butterfly_model(const ButterflyOptions& options) {
  scene::Model model;
  const float wing_length_m = float(options.wing_length_m);
  const BodySize size(options.wing_length_m);

  scene::Material wing;
  wing.name = "wing";
  wing.base_color = glm::vec4(1.0f);
  wing.texture = 0;
  wing.double_sided = true;  // the underside is seen on every upstroke
  wing.alpha_cutoff = 0.5f;  // the outline lives in the texture's alpha
  scene::Material body;
  body.name = "body";
  body.base_color = glm::vec4(0.018f, 0.015f, 0.012f, 1.0f);  // near black, linear
  model.materials = {wing, body};
  model.textures.push_back(paint_wing_texture(options.texture_size_px, options.texture_size_px));

  const int root = add_node(model, "butterfly", -1, glm::vec3(0.0f));
  const int body_node = add_node(model, "body", root, glm::vec3(0.0f));
  add_node(model, "thorax", body_node, glm::vec3(0.0f),
           add_mesh(model, make_ellipsoid("thorax", size.thorax_radii(), 9, 12, kBodyMaterial)));
  add_node(model, "head", body_node, size.head_centre(),
           add_mesh(model, make_ellipsoid("head", size.head_radii(), 5, 10, kBodyMaterial)));
  add_node(model, "abdomen", body_node, glm::vec3(0.0f), add_mesh(model, make_abdomen(size.s)));
  add_node(model, "antenna_left", body_node, glm::vec3(0.0f),
           add_mesh(model, make_antenna("antenna_left", size.s, 1.0f)));
  add_node(model, "antenna_right", body_node, glm::vec3(0.0f),
           add_mesh(model, make_antenna("antenna_right", size.s, -1.0f)));
  const glm::vec3 hinge = size.hinge();
  add_node(model, "wing_left", body_node, hinge,
           add_mesh(model, make_wing("wing_left", wing_length_m, 1.0f, 12, 12, kWingMaterial)));
  add_node(model, "wing_right", body_node, glm::vec3(-hinge.x, hinge.y, hinge.z),
           add_mesh(model, make_wing("wing_right", wing_length_m, -1.0f, 12, 12, kWingMaterial)));
  return model;
}

}  // namespace papilio::tools
