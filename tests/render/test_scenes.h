#pragma once
// Synthetic models and draw lists for the render tests: answers come from
// geometry (known sizes, known projections), not stored images.

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "base/image.h"
#include "render/gl/gl_context.h"
#include "scene/draw_list.h"
#include "scene/model.h"

namespace papilio::render::testing {

// sRGB byte a linear value encodes to (what the sRGB framebuffer writes).
inline int srgb_byte(float linear) {
  const float s =
      linear <= 0.0031308f ? linear * 12.92f : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  return static_cast<int>(std::lround(s * 255.0f));
}

inline const std::uint8_t* pixel(const papilio::Image& image, int x, int y) {
  return &image.rgba[(static_cast<std::size_t>(y) * image.width + x) * 4u];
}

// Flat square of side `side_m` in the model's x-z plane (normal +y), centred on the origin.
inline scene::Mesh square_mesh(float side_m, int material) {
  const float h = 0.5f * side_m;
  scene::Mesh mesh;
  mesh.name = "square";
  mesh.material = material;
  const glm::vec3 n{0.0f, 1.0f, 0.0f};
  mesh.vertices = {{{-h, 0.0f, -h}, n, {0.0f, 0.0f}},
                   {{h, 0.0f, -h}, n, {1.0f, 0.0f}},
                   {{h, 0.0f, h}, n, {1.0f, 1.0f}},
                   {{-h, 0.0f, h}, n, {0.0f, 1.0f}}};
  mesh.indices = {0, 2, 1, 0, 3, 2};
  return mesh;
}

// One double-sided flat-coloured square (no texture).
inline scene::Model square_model(float side_m, glm::vec4 color_linear) {
  scene::Model model;
  scene::Material material;
  material.name = "flat";
  material.base_color = color_linear;
  material.double_sided = true;
  model.materials.push_back(material);
  model.meshes.push_back(square_mesh(side_m, 0));
  scene::ModelNode node;
  node.name = "square";
  node.meshes = {0};
  model.nodes.push_back(node);
  return model;
}

// Lighting that makes every surface show exactly its base colour:
// no sun, ambient 1 from a white sky.
inline void make_lighting_flat(scene::FrameDrawList& frame) {
  frame.environment.filmic = false;  // the output is then the albedo itself
  frame.sun.intensity = 0.0f;
  frame.sun.ambient = 1.0f;
  frame.environment.sky_zenith_linear = glm::vec3(1.0f);
  frame.environment.sky_horizon_linear = glm::vec3(1.0f);
}

// Camera `height_m` above the origin looking straight down, image up = world +z.
inline scene::CameraView top_down_camera(float height_m, glm::mat4 projection) {
  scene::CameraView camera;
  camera.position_m = {0.0f, height_m, 0.0f};
  camera.view = glm::lookAt(camera.position_m, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
  camera.projection = projection;
  return camera;
}

// A butterfly-like model: a box body and two textured, double-sided,
// alpha-cut wings (a disc cut out of a striped texture).
inline scene::Model butterfly_like_model() {
  scene::Model model;
  papilio::Image tex;
  tex.width = tex.height = 64;
  tex.rgba.resize(64 * 64 * 4);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      std::uint8_t* p = &tex.rgba[(static_cast<std::size_t>(y) * 64 + x) * 4];
      const float dx = (static_cast<float>(x) + 0.5f) / 32.0f - 1.0f;
      const float dy = (static_cast<float>(y) + 0.5f) / 32.0f - 1.0f;
      const bool stripe = ((x / 8) % 2) == 0;
      p[0] = stripe ? 240 : 30;
      p[1] = stripe ? 200 : 30;
      p[2] = stripe ? 40 : 30;
      p[3] = dx * dx + dy * dy < 1.0f ? 255 : 0;
    }
  }
  model.textures.push_back(tex);
  scene::Material body;
  body.name = "body";
  body.base_color = {0.05f, 0.05f, 0.05f, 1.0f};
  scene::Material wing;
  wing.name = "wing";
  wing.texture = 0;
  wing.double_sided = true;
  wing.alpha_cutoff = 0.5f;
  model.materials = {body, wing};

  scene::Mesh box;
  box.name = "body";
  box.material = 0;
  const glm::vec3 half{0.01f, 0.01f, 0.04f};
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n(0.0f);
      n[axis] = static_cast<float>(sign);
      const glm::vec3 u = axis == 0   ? glm::vec3(0, 1, 0)
                          : axis == 1 ? glm::vec3(0, 0, 1)
                                      : glm::vec3(1, 0, 0);
      const glm::vec3 v = glm::cross(n, u);
      const auto base = static_cast<std::uint32_t>(box.vertices.size());
      for (int c = 0; c < 4; ++c) {
        const float su = (c == 1 || c == 2) ? 1.0f : -1.0f;
        const float sv = (c >= 2) ? 1.0f : -1.0f;
        box.vertices.push_back({(n + su * u + sv * v) * half, n, {0.0f, 0.0f}});
      }
      box.indices.insert(box.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  model.meshes.push_back(box);
  scene::Mesh wing_mesh = square_mesh(0.1f, 1);
  for (scene::Vertex& vertex : wing_mesh.vertices) vertex.position.x += 0.06f;
  model.meshes.push_back(wing_mesh);
  return model;
}

// A full-look frame: perspective side camera, sun, shadow, ground, sky, trail.
inline scene::FrameDrawList butterfly_like_frame(int width_px, int height_px) {
  scene::FrameDrawList frame;
  frame.camera.position_m = {0.6f, 0.2f, -0.9f};
  frame.camera.view =
      glm::lookAt(frame.camera.position_m, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  frame.camera.projection = glm::perspective(
      frame.camera.vertical_fov_rad, static_cast<float>(width_px) / static_cast<float>(height_px),
      frame.camera.near_m, frame.camera.far_m);
  frame.environment.ground_height_m = -0.25f;
  frame.environment.ground_tile_m = 0.25f;
  frame.shadow_focus_m = {0.0f, -0.25f, 0.0f};
  frame.shadow_radius_m = 1.0f;
  frame.items.push_back({0, glm::mat4(1.0f)});
  const float flap_rad = 0.4f;
  frame.items.push_back({1, glm::rotate(glm::mat4(1.0f), flap_rad, glm::vec3(0, 0, 1))});
  frame.items.push_back({1, glm::scale(glm::rotate(glm::mat4(1.0f), -flap_rad, glm::vec3(0, 0, 1)),
                                       glm::vec3(-1.0f, 1.0f, 1.0f))});
  for (int i = 0; i <= 60; ++i) {
    const float t = static_cast<float>(i) / 60.0f;
    frame.trail.points_m.push_back({0.1f * std::sin(6.0f * t), -0.2f + 0.1f * t, -1.0f + t});
  }
  return frame;
}

}  // namespace papilio::render::testing
