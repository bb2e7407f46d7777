#include "render/passes/mesh_pass.h"

namespace papilio::render::detail {
namespace {
constexpr int kAlbedoUnit = 0;
constexpr int kSelfShadowUnit = 1;
constexpr int kSunShadowUnit = 2;
// Slope-scaled depth offset of the self-shadow map, in GL's polygon-offset
// units (factor x depth slope + units x the smallest depth step).
constexpr float kSelfOffsetFactor = 1.5f, kSelfOffsetUnits = 4.0f;
// Lookup point pushed off the surface towards the sun by this many texels: a
// wing is a single sheet, and its own depth must not shadow its far side.
constexpr float kSelfNormalOffsetTexels = 1.5f;

// The butterfly's surfaces (scene::Surface): how much sun a wing lets
// through from behind, its grazing sheen, the body's rim fuzz.
struct SurfaceLook {
  float translucency = 0, sheen = 0, fuzz = 0;
};
SurfaceLook look_of(scene::Surface s) {
  switch (s) {
    case scene::Surface::wing:
      return {0.45f, 0.25f, 0.0f};
    case scene::Surface::body:
      return {0.0f, 0.0f, 0.6f};
    case scene::Surface::plain:
      break;
  }
  return {};
}

void bind_albedo(const GpuModel& model, const scene::Material& material) {
  glActiveTexture(GL_TEXTURE0 + kAlbedoUnit);
  glBindTexture(GL_TEXTURE_2D, model.texture(material.texture));
}
}  // namespace

MeshPass::MeshPass()
    : lit_("mesh", {{GL_VERTEX_SHADER, {"mesh.vert"}},
                    {GL_FRAGMENT_SHADER, {"lighting.glsl", "mesh.frag"}}}),
      lighting_(lit_),
      world_to_clip_(lit_.uniform("u_world_to_clip")),
      base_color_(lit_.uniform("u_base_color")),
      use_texture_(lit_.uniform("u_use_texture")),
      alpha_cutoff_(lit_.uniform("u_alpha_cutoff")),
      camera_(lit_.uniform("u_camera_m")),
      translucency_(lit_.uniform("u_translucency")),
      sheen_(lit_.uniform("u_sheen")),
      fuzz_(lit_.uniform("u_fuzz")),
      self_shadow_(lit_.uniform("u_self_shadow")),
      world_to_self_uv_(lit_.uniform("u_world_to_self_uv")),
      self_texel_uv_(lit_.uniform("u_self_texel_uv")),
      self_offset_m_(lit_.uniform("u_self_offset_m")),
      sun_shadow_(lit_.uniform("u_sun_shadow")),
      world_to_sun_uv_(lit_.uniform("u_world_to_sun_uv")),
      sun_texel_uv_(lit_.uniform("u_sun_texel_uv")),
      sun_offset_m_(lit_.uniform("u_sun_offset_m")),
      sun_region_uv_(lit_.uniform("u_sun_region_uv")),
      shadow_("shadow",
              {{GL_VERTEX_SHADER, {"shadow.vert"}}, {GL_FRAGMENT_SHADER, {"shadow.frag"}}}),
      shadow_world_to_light_(shadow_.uniform("u_world_to_light_clip")),
      shadow_base_alpha_(shadow_.uniform("u_base_alpha")),
      shadow_use_texture_(shadow_.uniform("u_use_texture")),
      shadow_alpha_cutoff_(shadow_.uniform("u_alpha_cutoff")) {
  lit_.use();
  set_uniform(lit_.uniform("u_albedo"), kAlbedoUnit);
  set_uniform(lit_.uniform("u_self_shadow_map"), kSelfShadowUnit);
  set_uniform(lit_.uniform("u_sun_shadow_map"), kSunShadowUnit);
  shadow_.use();
  set_uniform(shadow_.uniform("u_albedo"), kAlbedoUnit);
  glUseProgram(0);
}

void MeshPass::draw_shadow_casters(const GpuModel& model, const scene::FrameDrawList& frame,
                                   const glm::mat4& world_to_light_clip, int map_size_px,
                                   bool self_map, ItemFilter filter) {
  shadow_.use();
  set_uniform(shadow_world_to_light_, world_to_light_clip);
  if (self_map) {
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(kSelfOffsetFactor, kSelfOffsetUnits);
  }
  // Both faces cast: wings are thin and seen by the sun from either side.
  glDisable(GL_CULL_FACE);
  for (const InstanceGroup& group :
       shadow_instances_.fill(model, frame, world_to_light_clip, map_size_px, filter)) {
    const GpuMesh& mesh = InstanceBuffer::mesh_of(model, group);
    const scene::Material& material = model.material(mesh.material);
    set_uniform(shadow_base_alpha_, material.base_color.a);
    set_uniform(shadow_use_texture_, material.texture >= 0 ? 1 : 0);
    set_uniform(shadow_alpha_cutoff_, material.alpha_cutoff);
    bind_albedo(model, material);
    shadow_instances_.draw(model, group);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
}

void MeshPass::draw_lit(const GpuModel& model, const scene::FrameDrawList& frame,
                        const FrameConstants& constants, const SelfShadowMap* self_shadow,
                        const SetShadowMaps* set_shadow, int target_height_px) {
  lit_.use();
  lighting_.set(frame, constants);
  if (self_shadow != nullptr) {
    set_uniform(world_to_self_uv_, self_shadow->view.world_to_uv);
    set_uniform(self_texel_uv_, 1.0f / static_cast<float>(self_shadow->size_px));
    set_uniform(self_offset_m_, kSelfNormalOffsetTexels * self_shadow->view.texel_m);
    glActiveTexture(GL_TEXTURE0 + kSelfShadowUnit);
    glBindTexture(GL_TEXTURE_2D, self_shadow->depth_texture);
  }
  set_uniform(sun_shadow_, 0);
  if (set_shadow != nullptr) {
    set_uniform(world_to_sun_uv_, set_shadow->world_to_uv);
    set_uniform(sun_texel_uv_, 1.0f / static_cast<float>(set_shadow->size_px));
    set_uniform(sun_offset_m_, kSelfNormalOffsetTexels * set_shadow->texel_m);
    set_uniform(sun_region_uv_, set_shadow->region_uv);
  }
  set_uniform(world_to_clip_, constants.world_to_clip);
  set_uniform(camera_, frame.camera.position_m);
  GLuint bound_sun_map = 0;
  int bound_self = -1;
  for (const InstanceGroup& group :
       lit_instances_.fill(model, frame, constants.world_to_clip, target_height_px)) {
    // The self map is the butterflies' alone: on the set it would darken
    // their shadow twice (the sun's map has it).
    const int self = self_shadow != nullptr && !group.set ? 1 : 0;
    if (self != bound_self) {
      set_uniform(self_shadow_, self);
      bound_self = self;
    }
    if (set_shadow != nullptr) {
      // The set receives every caster's shadow from the sun's map; a
      // butterfly the set's, its own from the self map.
      const GLuint map = group.set ? set_shadow->world : set_shadow->set_only;
      if (map != bound_sun_map) {
        set_uniform(sun_shadow_, 1);
        glActiveTexture(GL_TEXTURE0 + kSunShadowUnit);
        glBindTexture(GL_TEXTURE_2D, map);
        bound_sun_map = map;
      }
    }
    const GpuMesh& mesh = InstanceBuffer::mesh_of(model, group);
    const scene::Material& material = model.material(mesh.material);
    if (material.double_sided) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
    }
    // A mirroring transform (say, one wing reflected from the other) flips the
    // winding, so front faces turn clockwise.
    glFrontFace(group.mirrored ? GL_CW : GL_CCW);
    set_uniform(base_color_, material.base_color);
    set_uniform(use_texture_, material.texture >= 0 ? 1 : 0);
    set_uniform(alpha_cutoff_, material.alpha_cutoff);
    const SurfaceLook look = look_of(group.surface);
    set_uniform(translucency_, look.translucency);
    set_uniform(sheen_, look.sheen);
    set_uniform(fuzz_, look.fuzz);
    bind_albedo(model, material);
    lit_instances_.draw(model, group);
  }
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
}

}  // namespace papilio::render::detail
