#include "render/passes/plant_pass.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/frame/frame_bounds.h"
#include "scene/meadow_plants.h"

namespace papilio::render::detail {
namespace {

struct PlantVertex {
  glm::vec3 position;  // in units of the plant's height
  glm::vec2 part;      // kind (0 tuft, 1 flower), takes the tint
  glm::vec3 corner;    // barycentric: 1 at this vertex, 0 on the opposite edge
};

struct PlantInstance {
  glm::vec4 place;  // x, z, turn, height
  glm::vec4 tint;   // rgb, kind
};

// An edge shared with a neighbouring triangle (between two petals) must not
// fade: lifting the barycentric of the corner opposite it by a constant puts
// that edge thousands of pixels away (plant.frag), derivatives unchanged.
constexpr float kInnerEdge = 16.0f;
// plant.geom's greatest corner move (8 u_grow_px, u_grow_px = 1) and a pixel.
constexpr float kPlantCullMarginPx = 10.0f;

void triangle(std::vector<PlantVertex>& v, glm::vec3 a, glm::vec3 b, glm::vec3 c, float kind,
              float tinted, glm::vec3 inner = glm::vec3(0.0f)) {
  v.push_back({a, {kind, tinted}, glm::vec3(1, 0, 0) + inner});
  v.push_back({b, {kind, tinted}, glm::vec3(0, 1, 0) + inner});
  v.push_back({c, {kind, tinted}, glm::vec3(0, 0, 1) + inner});
}

// A tuft: seven blades fanning out and leaning. A flower: a stem and five
// petals round its head.
std::vector<PlantVertex> plant_model() {
  std::vector<PlantVertex> v;
  for (int i = 0; i < 7; ++i) {
    const float a = 6.2831853f * i / 7.0f, lean = 0.25f + 0.05f * (i % 3);
    const glm::vec3 out(std::cos(a), 0.0f, std::sin(a)), side(-out.z, 0.0f, out.x);
    triangle(v, 0.02f * out - 0.07f * side, 0.02f * out + 0.07f * side,
             lean * out + glm::vec3(0.0f, 0.85f + 0.05f * (i % 2), 0.0f), 0.0f, 1.0f);
  }
  triangle(v, {-0.02f, 0, 0}, {0.02f, 0, 0}, {0.0f, 1.0f, 0.01f}, 1.0f, 0.0f);
  for (int i = 0; i < 5; ++i) {
    const float a = 6.2831853f * i / 5.0f, b = a + 6.2831853f / 10.0f, c = a - 6.2831853f / 10.0f;
    const glm::vec3 top(0.0f, 1.0f, 0.0f);
    triangle(v, top, top + 0.28f * glm::vec3(std::cos(b), 0.05f, std::sin(b)),
             top + 0.28f * glm::vec3(std::cos(c), 0.05f, std::sin(c)), 1.0f, 1.0f,
             glm::vec3(0.0f, kInnerEdge, kInnerEdge));  // only the rim is an outline
  }
  return v;
}

}  // namespace

PlantPass::PlantPass()
    : program_("plant", {{GL_VERTEX_SHADER, {"plant.vert"}},
                         {GL_GEOMETRY_SHADER, {"plant.geom"}},
                         {GL_FRAGMENT_SHADER, {"lighting.glsl", "plant.frag"}}}),
      data_("plant data", {{GL_VERTEX_SHADER, {"plant.vert"}},
                           {GL_GEOMETRY_SHADER, {"plant.geom"}},
                           {GL_FRAGMENT_SHADER, {"data_sample.glsl", "plant_data.frag"}}}),
      lighting_(program_),
      world_to_clip_(program_.uniform("u_world_to_clip")),
      ground_y_(program_.uniform("u_ground_y_m")),
      camera_(program_.uniform("u_camera_m")),
      viewport_(program_.uniform("u_viewport_px")),
      data_uniforms_{data_.uniform("u_world_to_clip"),
                     data_.uniform("u_previous_world_to_clip"),
                     data_.uniform("u_next_world_to_clip"),
                     data_.uniform("u_ground_y_m"),
                     data_.uniform("u_camera_m"),
                     data_.uniform("u_viewport_px"),
                     data_.uniform("u_matte_id")},
      vertex_array_(GlKind::vertex_array),
      model_(GlKind::buffer),
      instances_(GlKind::buffer) {
  // The model, then its triangles in the opposite order: drawn front to back
  // beneath, a plant's blades then stack as they do drawn over.
  const std::vector<PlantVertex> forward = plant_model();
  model_vertices_ = static_cast<GLsizei>(forward.size());
  std::vector<PlantVertex> model = forward;
  for (std::size_t t = forward.size() / 3; t-- > 0;)
    model.insert(model.end(), forward.begin() + 3 * t, forward.begin() + 3 * t + 3);
  glBindVertexArray(vertex_array_.id());
  glBindBuffer(GL_ARRAY_BUFFER, model_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(model.size() * sizeof(PlantVertex)),
               model.data(), GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(PlantVertex), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(PlantVertex),
                        reinterpret_cast<const void*>(offsetof(PlantVertex, part)));
  glEnableVertexAttribArray(4);
  glVertexAttribPointer(4, 3, GL_FLOAT, GL_FALSE, sizeof(PlantVertex),
                        reinterpret_cast<const void*>(offsetof(PlantVertex, corner)));
  glBindBuffer(GL_ARRAY_BUFFER, instances_.id());
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(PlantInstance), nullptr);
  glVertexAttribDivisor(2, 1);
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, sizeof(PlantInstance),
                        reinterpret_cast<const void*>(offsetof(PlantInstance, tint)));
  glVertexAttribDivisor(3, 1);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  program_.use();
  // Fragments up to a pixel outside the outline: enough for the half-pixel
  // box filter with room for the tip's clamp.
  set_uniform(program_.uniform("u_grow_px"), 1.0f);
  data_.use();
  set_uniform(data_.uniform("u_grow_px"), 0.0f);  // the data passes' MSAA covers the edges
  glUseProgram(0);
}

GLsizei PlantPass::upload_instances(const scene::FrameDrawList& frame,
                                    const FrameConstants& constants, glm::ivec2 viewport_px,
                                    bool front_to_back) {
  const scene::Environment& env = frame.environment;
  const glm::vec2 camera_xz(frame.camera.position_m.x, frame.camera.position_m.z);
  std::vector<PlantInstance> instances;
  for (const scene::Plant& p :
       scene::plants_near(camera_xz, scene::kPlantRadiusM, env.seed, env.bare_cells.get())) {
    // Off-screen plants cost llvmpipe their vertices and geometry shader on
    // one thread before clipping drops them. The box holds either shape
    // (plant_model: within 0.35 h of the stem, up to 1.02 h). plant.geom moves
    // a corner out by up to 8 u_grow_px (8 px), and a petal, outlined on its
    // rim alone, may show a faint strip that far out: a 10 px margin.
    const float h = p.height_m;
    const PlacedBox bounds{
        glm::vec3(p.position_xz_m.x - 0.5f * h, env.ground_height_m, p.position_xz_m.y - 0.5f * h),
        glm::vec3(p.position_xz_m.x + 0.5f * h, env.ground_height_m + 1.1f * h,
                  p.position_xz_m.y + 0.5f * h)};
    if (!box_may_show(bounds, constants.world_to_clip, viewport_px.x, viewport_px.y,
                      kPlantCullMarginPx))
      continue;
    instances.push_back({{p.position_xz_m.x, p.position_xz_m.y, p.turn_rad, p.height_m},
                         {p.color_linear, p.kind == scene::PlantKind::flower ? 1.0f : 0.0f}});
  }
  if (front_to_back) std::reverse(instances.begin(), instances.end());
  if (!instances.empty())
    upload_dynamic(instances_, instances.data(), instances.size() * sizeof(PlantInstance),
                   capacity_bytes_);
  return static_cast<GLsizei>(instances.size());
}

void PlantPass::draw_data(const scene::FrameDrawList& frame, const FrameConstants& constants,
                          glm::ivec2 viewport_px, const glm::mat4& previous_world_to_clip,
                          const glm::mat4& next_world_to_clip, float matte_id) {
  const GLsizei count = upload_instances(frame, constants, viewport_px, false);
  if (count == 0) return;
  data_.use();
  const DataUniforms& u = data_uniforms_;
  set_uniform(u.world_to_clip, constants.world_to_clip);
  set_uniform(u.previous_world_to_clip, previous_world_to_clip);
  set_uniform(u.next_world_to_clip, next_world_to_clip);
  set_uniform(u.ground_y, frame.environment.ground_height_m);
  set_uniform(u.camera, frame.camera.position_m);
  set_uniform(u.viewport, glm::vec2(viewport_px));
  set_uniform(u.matte_id, matte_id);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glBindVertexArray(vertex_array_.id());
  glDrawArraysInstanced(GL_TRIANGLES, 0, model_vertices_, count);
  glBindVertexArray(0);
}

void PlantPass::draw(const scene::FrameDrawList& frame, const FrameConstants& constants,
                     glm::ivec2 viewport_px, PlantTarget target) {
  const scene::Environment& env = frame.environment;
  const GLsizei count =
      upload_instances(frame, constants, viewport_px, target == PlantTarget::beneath);
  if (count == 0) return;
  program_.use();
  lighting_.set(frame, constants);
  set_uniform(world_to_clip_, constants.world_to_clip);
  set_uniform(ground_y_, env.ground_height_m);
  set_uniform(camera_, frame.camera.position_m);
  set_uniform(viewport_, glm::vec2(viewport_px));
  glDisable(GL_CULL_FACE);
  // Edges blend by their pixel coverage (plant.frag, premultiplied), over
  // the farther plants (back to front) or under the nearer (front to back).
  glEnable(GL_BLEND);
  if (target == PlantTarget::beneath) {
    glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthRange(0.25, 0.5);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
  } else {
    // The frame's alpha stays as the ground or the layer left it (opaque).
    glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    if (target == PlantTarget::over) {
      glDisable(GL_DEPTH_TEST);
    } else {
      glEnable(GL_DEPTH_TEST);
      glDepthRange(0.5, 1.0);
      glDepthFunc(GL_LESS);
      glDepthMask(GL_FALSE);
    }
  }
  glBindVertexArray(vertex_array_.id());
  glDrawArraysInstanced(GL_TRIANGLES, target == PlantTarget::beneath ? model_vertices_ : 0,
                        model_vertices_, count);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDepthRange(0.0, 1.0);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
}

}  // namespace papilio::render::detail
