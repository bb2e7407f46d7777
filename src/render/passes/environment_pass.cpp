#include "render/passes/environment_pass.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace papilio::render::detail {
namespace {
constexpr int kShadowUnit = 1;
constexpr int kLayerUnit = 2;
constexpr int kLayerDepthUnit = 3;

void draw_fullscreen_triangle() { glDrawArrays(GL_TRIANGLES, 0, 3); }
}  // namespace

EnvironmentPass::GroundUniforms::GroundUniforms(const ShaderProgram& program)
    : lighting(program),
      clip_to_world(program.uniform("u_clip_to_world")),
      ground_y(program.uniform("u_ground_y_m")),
      half_extent(program.uniform("u_half_extent_m")),
      tile(program.uniform("u_tile_m")),
      ground_a(program.uniform("u_ground_a")),
      ground_b(program.uniform("u_ground_b")),
      camera(program.uniform("u_camera_m")),
      fade_start(program.uniform("u_fade_start_m")),
      fade_end(program.uniform("u_fade_end_m")) {}

void EnvironmentPass::GroundUniforms::set(const scene::FrameDrawList& frame,
                                          const FrameConstants& constants) const {
  const scene::Environment& env = frame.environment;
  const float far_m = frame.camera.far_m > 0.0f ? frame.camera.far_m : 200.0f;
  lighting.set(frame, constants);
  set_uniform(clip_to_world, constants.clip_to_world);
  set_uniform(ground_y, env.ground_height_m);
  // A square centred under the camera and reaching the far plane: it looks endless.
  set_uniform(half_extent, far_m);
  set_uniform(tile, env.ground_tile_m);
  set_uniform(ground_a, env.ground_linear_a);
  set_uniform(ground_b, env.ground_linear_b);
  set_uniform(camera, frame.camera.position_m);
  set_uniform(fade_start, 0.2f * far_m);
  set_uniform(fade_end, 0.95f * far_m);
}

namespace {
ShaderProgram environment_program(const char* label, scene::EnvironmentStyle style,
                                  std::string_view fragment_file) {
  const std::string defines = "#define STYLE " + std::to_string(static_cast<int>(style)) + "\n";
  return ShaderProgram(
      label, {{GL_VERTEX_SHADER, {"environment.vert"}},
              {GL_FRAGMENT_SHADER, {"lighting.glsl", "environment.glsl", fragment_file}, defines}});
}
}  // namespace

EnvironmentPass::StylePrograms::StylePrograms(scene::EnvironmentStyle style)
    : sky(environment_program("sky", style, "sky.frag")),
      sky_uniforms(sky),
      ground(environment_program("environment", style, "environment.frag")),
      ground_uniforms(ground),
      shadowed(environment_program("ground shadow", style, "ground_shadow.frag")),
      shadowed_uniforms(shadowed),
      world_to_shadow_uv(shadowed.uniform("u_world_to_shadow_uv")),
      shadow_texel(shadowed.uniform("u_shadow_texel")),
      region_uv(shadowed.uniform("u_region_uv")) {
  shadowed.use();
  set_uniform(shadowed.uniform("u_shadow_map"), kShadowUnit);
  glUseProgram(0);
}

EnvironmentPass::CompositeProgram::CompositeProgram(bool multisampled, bool mark_covered)
    : program(multisampled ? "composite (multisampled)" : "composite",
              {{GL_VERTEX_SHADER, {"fullscreen.vert"}},
               {GL_FRAGMENT_SHADER,
                {multisampled ? "composite_ms.frag" : "composite.frag"},
                std::string("#define MARK_COVERED ") + (mark_covered ? "1" : "0") + "\n"}}),
      samples(multisampled ? program.uniform("u_samples") : -1) {
  program.use();
  set_uniform(program.uniform("u_layer"), kLayerUnit);
  if (mark_covered) set_uniform(program.uniform("u_layer_depth"), kLayerDepthUnit);
  glUseProgram(0);
}

EnvironmentPass::EnvironmentPass() : empty_vertex_array_(GlKind::vertex_array) {
  for (const bool multisampled : {false, true})
    for (const bool mark : {false, true}) composites_.emplace_back(multisampled, mark);
}

const EnvironmentPass::StylePrograms& EnvironmentPass::programs(
    scene::EnvironmentStyle style) const {
  const auto index = static_cast<std::size_t>(style);
  if (index >= styles_.size()) throw std::logic_error("unknown environment style");
  if (!styles_[index]) styles_[index] = std::make_unique<StylePrograms>(style);
  return *styles_[index];
}

void EnvironmentPass::draw_background(const scene::FrameDrawList& frame,
                                      const FrameConstants& constants, const FrameBounds& bounds,
                                      const ShadowMap* shadow_map, bool beneath) const {
  const StylePrograms& p = programs(frame.environment.style);
  const auto draw_in = [this](const std::vector<PixelBox>& boxes) {
    glBindVertexArray(empty_vertex_array_.id());
    for (const PixelBox& box : boxes) {
      glScissor(box.x0, box.y0, box.width(), box.height());
      draw_fullscreen_triangle();
    }
  };
  if (beneath) {
    // The quad, at depth 0.25 here, passes where the composite left 0 (uncovered).
    glDepthRange(0.0, 0.5);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
  } else {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
  }
  glEnable(GL_SCISSOR_TEST);
  const std::vector<PixelBox> sky_boxes = box_minus(bounds.screen, bounds.ground);
  if (!sky_boxes.empty()) {
    p.sky.use();
    p.sky_uniforms.set(frame, constants);
    draw_in(sky_boxes);
  }
  const bool shadowed = shadow_map != nullptr && bounds.shadow && !bounds.shadow_screen.empty();
  const PixelBox shadow_box = shadowed ? bounds.shadow_screen : PixelBox{};
  const std::vector<PixelBox> ground_boxes = box_minus(bounds.ground, shadow_box);
  if (!ground_boxes.empty()) {
    p.ground.use();
    p.ground_uniforms.set(frame, constants);
    draw_in(ground_boxes);
  }
  if (shadowed) {
    const PixelBox both = box_intersection(bounds.ground, shadow_box);
    if (!both.empty()) {
      p.shadowed.use();
      p.shadowed_uniforms.set(frame, constants);
      set_uniform(p.world_to_shadow_uv, constants.world_to_shadow_uv);
      set_uniform(p.shadow_texel, glm::vec2(1.0f / static_cast<float>(shadow_map->size_px())));
      set_uniform(p.region_uv, bounds.shadow_region_uv);
      glActiveTexture(GL_TEXTURE0 + kShadowUnit);
      glBindTexture(GL_TEXTURE_2D, shadow_map->depth_texture());
      draw_in({both});
      glBindTexture(GL_TEXTURE_2D, 0);
    }
  }
  glDepthRange(0.0, 1.0);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
}

void EnvironmentPass::composite_layer(GLuint layer_texture, GLuint layer_depth_texture, int samples,
                                      const PixelBox& box, bool mark_covered) const {
  if (box.empty()) return;
  const GLenum target = samples > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  const CompositeProgram& c = composites_[2 * (samples > 0) + mark_covered];
  c.program.use();
  if (samples > 0) set_uniform(c.samples, samples);
  glActiveTexture(GL_TEXTURE0 + kLayerUnit);
  glBindTexture(target, layer_texture);
  if (mark_covered) {
    glActiveTexture(GL_TEXTURE0 + kLayerDepthUnit);
    glBindTexture(target, layer_depth_texture);
    // Every pixel of the box written, colour and depth.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  } else {
    glDisable(GL_DEPTH_TEST);  // and so no depth is written
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  glEnable(GL_SCISSOR_TEST);
  glScissor(box.x0, box.y0, box.width(), box.height());
  glBindVertexArray(empty_vertex_array_.id());
  draw_fullscreen_triangle();
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  if (mark_covered) {
    glBindTexture(target, 0);
    glActiveTexture(GL_TEXTURE0 + kLayerUnit);
  }
  glBindTexture(target, 0);
}

}  // namespace papilio::render::detail
