#include "render/environment_pass.h"

namespace papilio::render::detail {
namespace {
constexpr int kShadowUnit = 1;
constexpr int kLayerUnit = 2;
}  // namespace

EnvironmentPass::EnvironmentPass()
    : empty_vertex_array_(GlKind::vertex_array),
      ground_("ground", {{GL_VERTEX_SHADER, {"ground.vert"}},
                         {GL_FRAGMENT_SHADER, {"lighting.glsl", "ground.frag"}}}),
      ground_lighting_(ground_),
      center_xz_(ground_.uniform("u_center_xz_m")),
      half_extent_(ground_.uniform("u_half_extent_m")),
      ground_y_(ground_.uniform("u_ground_y_m")),
      ground_world_to_clip_(ground_.uniform("u_world_to_clip")),
      tile_(ground_.uniform("u_tile_m")),
      ground_a_(ground_.uniform("u_ground_a")),
      ground_b_(ground_.uniform("u_ground_b")),
      camera_(ground_.uniform("u_camera_m")),
      fade_start_(ground_.uniform("u_fade_start_m")),
      fade_end_(ground_.uniform("u_fade_end_m")),
      shadows_(ground_.uniform("u_shadows")),
      world_to_shadow_uv_(ground_.uniform("u_world_to_shadow_uv")),
      shadow_texel_(ground_.uniform("u_shadow_texel")),
      sky_("sky", {{GL_VERTEX_SHADER, {"sky.vert"}},
                   {GL_FRAGMENT_SHADER, {"lighting.glsl", "sky.frag"}}}),
      sky_lighting_(sky_),
      clip_to_world_(sky_.uniform("u_clip_to_world")),
      composite_("composite", {{GL_VERTEX_SHADER, {"composite.vert"}},
                               {GL_FRAGMENT_SHADER, {"composite.frag"}}}) {
  ground_.use();
  set_uniform(ground_.uniform("u_shadow_map"), kShadowUnit);
  composite_.use();
  set_uniform(composite_.uniform("u_layer"), kLayerUnit);
  glUseProgram(0);
}

void EnvironmentPass::draw_ground(const scene::FrameDrawList& frame,
                                  const FrameConstants& constants,
                                  const ShadowMap& shadow_map) const {
  const scene::Environment& env = frame.environment;
  const float far_m = frame.camera.far_m > 0.0f ? frame.camera.far_m : 200.0f;
  ground_.use();
  ground_lighting_.set(frame, constants);
  // Centred under the camera and reaching the far plane: it looks endless.
  set_uniform(center_xz_, glm::vec2(frame.camera.position_m.x, frame.camera.position_m.z));
  set_uniform(half_extent_, far_m);
  set_uniform(ground_y_, env.ground_height_m);
  set_uniform(ground_world_to_clip_, constants.world_to_clip);
  set_uniform(tile_, env.ground_tile_m);
  set_uniform(ground_a_, env.ground_linear_a);
  set_uniform(ground_b_, env.ground_linear_b);
  set_uniform(camera_, frame.camera.position_m);
  set_uniform(fade_start_, 0.2f * far_m);
  set_uniform(fade_end_, 0.95f * far_m);
  set_uniform(shadows_, constants.shadows ? 1 : 0);
  set_uniform(world_to_shadow_uv_, constants.world_to_shadow_uv);
  set_uniform(shadow_texel_, glm::vec2(1.0f / static_cast<float>(shadow_map.size_px())));
  glActiveTexture(GL_TEXTURE0 + kShadowUnit);
  glBindTexture(GL_TEXTURE_2D, shadow_map.depth_texture());
  glBindVertexArray(empty_vertex_array_.id());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
}

void EnvironmentPass::draw_sky(const scene::FrameDrawList& frame,
                               const FrameConstants& constants) const {
  sky_.use();
  sky_lighting_.set(frame, constants);
  set_uniform(clip_to_world_, constants.clip_to_world);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glBindVertexArray(empty_vertex_array_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

void EnvironmentPass::composite_layer(GLuint layer_texture) const {
  composite_.use();
  glActiveTexture(GL_TEXTURE0 + kLayerUnit);
  glBindTexture(GL_TEXTURE_2D, layer_texture);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(empty_vertex_array_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace papilio::render::detail
