#include "render/environment_pass.h"

namespace papilio::render::detail {
namespace {
constexpr int kShadowUnit = 1;
constexpr int kLayerUnit = 2;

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
      fade_end(program.uniform("u_fade_end_m")),
      style(program.uniform("u_style")) {}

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
  set_uniform(style, static_cast<int>(env.style));
}

EnvironmentPass::EnvironmentPass()
    : empty_vertex_array_(GlKind::vertex_array),
      background_("environment", {{GL_VERTEX_SHADER, {"environment.vert"}},
                                  {GL_FRAGMENT_SHADER,
                                   {"lighting.glsl", "environment.glsl", "environment.frag"}}}),
      background_uniforms_(background_),
      shadowed_("ground shadow", {{GL_VERTEX_SHADER, {"environment.vert"}},
                                  {GL_FRAGMENT_SHADER,
                                   {"lighting.glsl", "environment.glsl", "ground_shadow.frag"}}}),
      shadowed_uniforms_(shadowed_),
      world_to_shadow_uv_(shadowed_.uniform("u_world_to_shadow_uv")),
      shadow_texel_(shadowed_.uniform("u_shadow_texel")),
      region_uv_(shadowed_.uniform("u_region_uv")),
      composite_("composite", {{GL_VERTEX_SHADER, {"fullscreen.vert"}},
                               {GL_FRAGMENT_SHADER, {"composite.frag"}}}),
      composite_ms_("composite (multisampled)", {{GL_VERTEX_SHADER, {"fullscreen.vert"}},
                                                 {GL_FRAGMENT_SHADER, {"composite_ms.frag"}}}),
      composite_ms_samples_(composite_ms_.uniform("u_samples")) {
  shadowed_.use();
  set_uniform(shadowed_.uniform("u_shadow_map"), kShadowUnit);
  composite_.use();
  set_uniform(composite_.uniform("u_layer"), kLayerUnit);
  composite_ms_.use();
  set_uniform(composite_ms_.uniform("u_layer"), kLayerUnit);
  glUseProgram(0);
}

void EnvironmentPass::draw_background(const scene::FrameDrawList& frame,
                                      const FrameConstants& constants) const {
  background_.use();
  background_uniforms_.set(frame, constants);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(empty_vertex_array_.id());
  draw_fullscreen_triangle();
  glEnable(GL_DEPTH_TEST);
}

void EnvironmentPass::draw_background_with_shadow(const scene::FrameDrawList& frame,
                                                  const FrameConstants& constants,
                                                  const FrameBounds& bounds,
                                                  const ShadowMap& shadow_map) const {
  if (!bounds.shadow || bounds.shadow_screen.empty()) {
    draw_background(frame, constants);
    return;
  }
  shadowed_.use();
  shadowed_uniforms_.set(frame, constants);
  set_uniform(world_to_shadow_uv_, constants.world_to_shadow_uv);
  set_uniform(shadow_texel_, glm::vec2(1.0f / static_cast<float>(shadow_map.size_px())));
  set_uniform(region_uv_, bounds.shadow_region_uv);
  glActiveTexture(GL_TEXTURE0 + kShadowUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_map.depth_texture());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glBindVertexArray(empty_vertex_array_.id());
  draw_fullscreen_triangle();
  glEnable(GL_DEPTH_TEST);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void EnvironmentPass::composite_layer(GLuint layer_texture, int samples,
                                      const PixelBox& box) const {
  if (box.empty()) return;
  const GLenum target = samples > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
  if (samples > 0) {
    composite_ms_.use();
    set_uniform(composite_ms_samples_, samples);
  } else {
    composite_.use();
  }
  glActiveTexture(GL_TEXTURE0 + kLayerUnit);
  glBindTexture(target, layer_texture);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  glScissor(box.x0, box.y0, box.width(), box.height());
  glBindVertexArray(empty_vertex_array_.id());
  draw_fullscreen_triangle();
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glBindTexture(target, 0);
}

}  // namespace papilio::render::detail
