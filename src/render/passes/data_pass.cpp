#include "render/passes/data_pass.h"

#include <string>

#include "render/frame/float_readback.h"
#include "render/gl/gl_check.h"

namespace papilio::render::detail {
namespace {
constexpr int kAlbedoUnit = 0;
constexpr int kDataUnit = 1;
}  // namespace

DataPass::DataPass(int width_px, int height_px, int msaa)
    : width_px_(width_px),
      height_px_(height_px),
      samples_(msaa <= 1 ? 1 : msaa),
      mesh_("data mesh", {{GL_VERTEX_SHADER, {"data_mesh.vert"}},
                          {GL_FRAGMENT_SHADER, {"data_sample.glsl", "data_mesh.frag"}}}),
      resolve_("data resolve", {{GL_VERTEX_SHADER, {"environment.vert"}},
                                {GL_FRAGMENT_SHADER, {"data_sample.glsl", "data_resolve.frag"}}}),
      mesh_uniforms_{mesh_.uniform("u_world_to_clip"),
                     mesh_.uniform("u_previous_world_to_clip"),
                     mesh_.uniform("u_next_world_to_clip"),
                     mesh_.uniform("u_camera_m"),
                     mesh_.uniform("u_viewport_px"),
                     mesh_.uniform("u_model_to_world"),
                     mesh_.uniform("u_previous_model_to_world"),
                     mesh_.uniform("u_next_model_to_world"),
                     mesh_.uniform("u_matte_id"),
                     mesh_.uniform("u_base_alpha"),
                     mesh_.uniform("u_use_texture"),
                     mesh_.uniform("u_alpha_cutoff")},
      resolve_uniforms_{resolve_.uniform("u_clip_to_world"),
                        resolve_.uniform("u_ground"),
                        resolve_.uniform("u_ground_y_m"),
                        resolve_.uniform("u_half_extent_m"),
                        resolve_.uniform("u_camera_m"),
                        resolve_.uniform("u_world_to_clip"),
                        resolve_.uniform("u_previous_world_to_clip"),
                        resolve_.uniform("u_next_world_to_clip"),
                        resolve_.uniform("u_viewport_px"),
                        resolve_.uniform("u_ground_matte_id")},
      samples_fbo_(GlKind::framebuffer),
      samples_texture_(GlKind::texture),
      samples_depth_(GlKind::renderbuffer),
      resolved_fbo_(GlKind::framebuffer),
      resolved_{GlObject(GlKind::renderbuffer), GlObject(GlKind::renderbuffer),
                GlObject(GlKind::renderbuffer), GlObject(GlKind::renderbuffer),
                GlObject(GlKind::renderbuffer)},
      empty_vertex_array_(GlKind::vertex_array) {
  const std::string size = std::to_string(width_px) + "x" + std::to_string(height_px);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, samples_texture_.id());
  glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples_, GL_RGBA32UI, width_px, height_px,
                          GL_TRUE);
  glGetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &samples_);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, samples_depth_.id());
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH_COMPONENT24, width_px,
                                   height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, samples_fbo_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                         samples_texture_.id(), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                            samples_depth_.id());
  check_framebuffer(GL_FRAMEBUFFER, "data passes' samples (" + size + ")");

  glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_.id());
  const GLenum attachments[kResolvedTargets] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1,
                                                GL_COLOR_ATTACHMENT2, GL_COLOR_ATTACHMENT3,
                                                GL_COLOR_ATTACHMENT4};
  for (int i = 0; i < kResolvedTargets; ++i) {
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_[i].id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA32F, width_px, height_px);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachments[i], GL_RENDERBUFFER, resolved_[i].id());
  }
  glDrawBuffers(kResolvedTargets, attachments);
  check_framebuffer(GL_FRAMEBUFFER, "data passes (" + size + ")");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);

  mesh_.use();
  set_uniform(mesh_.uniform("u_albedo"), kAlbedoUnit);
  resolve_.use();
  set_uniform(resolve_.uniform("u_data"), kDataUnit);
  set_uniform(resolve_.uniform("u_samples"), samples_);
  glUseProgram(0);
  check_gl("creating the data passes");
}

void DataPass::draw(const GpuModel& model, const scene::FrameDrawList& frame,
                    const FrameConstants& constants, const DataPassInput& input,
                    PlantPass& plants) const {
  const glm::vec2 viewport(static_cast<float>(width_px_), static_cast<float>(height_px_));
  glBindFramebuffer(GL_FRAMEBUFFER, samples_fbo_.id());
  glViewport(0, 0, width_px_, height_px_);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  // Id 0 marks a sample nothing covered: the resolve gives it the ground or sky.
  const GLuint nothing[4] = {0, 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, nothing);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);

  // The plants stand on the ground, so none is behind it: they need no
  // ground depth to test against.
  // No ground in a transparent render, nor with style none.
  const bool ground =
      !frame.environment.transparent && frame.environment.style != scene::EnvironmentStyle::none;
  if (ground && frame.environment.style == scene::EnvironmentStyle::meadow)
    plants.draw_data(frame, constants, {width_px_, height_px_}, input.previous_world_to_clip,
                     input.next_world_to_clip, input.ground_matte_id);

  // The beauty lays the butterfly over its environment, never behind it (a
  // plant nearer the camera, a wing dipping below the ground): so here.
  glClear(GL_DEPTH_BUFFER_BIT);
  mesh_.use();
  const MeshUniforms& m = mesh_uniforms_;
  set_uniform(m.world_to_clip, constants.world_to_clip);
  set_uniform(m.previous_world_to_clip, input.previous_world_to_clip);
  set_uniform(m.next_world_to_clip, input.next_world_to_clip);
  set_uniform(m.camera, frame.camera.position_m);
  set_uniform(m.viewport, viewport);
  glDisable(GL_CULL_FACE);  // both faces: the thin wings are seen from either side
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const scene::DrawItem& item = frame.items[i];
    const GpuMesh& mesh = model.mesh(item.mesh);
    if (mesh.index_count == 0) continue;
    const scene::Material& material = model.material(mesh.material);
    set_uniform(m.model_to_world, item.model_to_world);
    set_uniform(m.previous_model_to_world, input.previous_model_to_world[i]);
    set_uniform(m.next_model_to_world, input.next_model_to_world[i]);
    set_uniform(m.matte_id, input.item_matte_id[i]);
    set_uniform(m.base_alpha, material.base_color.a);
    set_uniform(m.use_texture, material.texture >= 0 ? 1 : 0);
    set_uniform(m.alpha_cutoff, material.alpha_cutoff);
    glActiveTexture(GL_TEXTURE0 + kAlbedoUnit);
    glBindTexture(GL_TEXTURE_2D, model.texture(material.texture));
    glBindVertexArray(mesh.vertex_array.id());
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  }

  glBindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_.id());
  glViewport(0, 0, width_px_, height_px_);
  glDisable(GL_DEPTH_TEST);
  resolve_.use();
  const ResolveUniforms& r = resolve_uniforms_;
  set_uniform(r.clip_to_world, constants.clip_to_world);
  set_uniform(r.ground, ground ? 1 : 0);
  set_uniform(r.ground_y, frame.environment.ground_height_m);
  set_uniform(r.half_extent, frame.camera.far_m);
  set_uniform(r.camera, frame.camera.position_m);
  set_uniform(r.world_to_clip, constants.world_to_clip);
  set_uniform(r.previous_world_to_clip, input.previous_world_to_clip);
  set_uniform(r.next_world_to_clip, input.next_world_to_clip);
  set_uniform(r.viewport, viewport);
  set_uniform(r.ground_matte_id, input.ground_matte_id);
  glActiveTexture(GL_TEXTURE0 + kDataUnit);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, samples_texture_.id());
  glBindVertexArray(empty_vertex_array_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glActiveTexture(GL_TEXTURE0);
  glEnable(GL_DEPTH_TEST);
}

void DataPass::read(const DataPassInput& input, DataPasses& out) const {
  // Only what was asked for: each target is 16 bytes a pixel to copy.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_.id());
  if (input.distance_and_motion) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    read_float_pixels(width_px_, height_px_, out.depth_motion);
  }
  if (input.previous_motion) {
    glReadBuffer(GL_COLOR_ATTACHMENT4);
    read_float_pixels(width_px_, height_px_, out.previous_motion);
  }
  if (input.mattes) {
    for (int k = 0; k < 3; ++k) {
      glReadBuffer(GL_COLOR_ATTACHMENT1 + static_cast<GLenum>(k));
      read_float_pixels(width_px_, height_px_, out.mattes[k]);
    }
  }
  glReadBuffer(GL_COLOR_ATTACHMENT0);
}

}  // namespace papilio::render::detail
