#include "render/passes/mesh_pass.h"

#include <utility>

namespace papilio::render::detail {
namespace {
constexpr int kAlbedoUnit = 0;
constexpr int kSelfShadowUnit = 1;
// The sun's map as the set receives it (every caster) and as a butterfly
// does (the set's casters alone): each variant reads its own unit.
constexpr int kSunShadowUnit = 2;
constexpr int kSetOnlySunShadowUnit = 3;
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

// lit_'s index of a variant.
std::size_t variant_index(bool set_surface, bool textured) {
  return (set_surface ? 2u : 0u) + (textured ? 1u : 0u);
}

void bind_albedo(const GpuModel& model, const scene::Material& material) {
  glActiveTexture(GL_TEXTURE0 + kAlbedoUnit);
  glBindTexture(GL_TEXTURE_2D, model.texture(material.texture));
}
}  // namespace

MeshPass::LitProgram::LitProgram(bool set_surface, bool textured)
    : program("mesh", {{GL_VERTEX_SHADER, {"mesh.vert"}},
                       {GL_FRAGMENT_SHADER,
                        {"lighting.glsl", "mesh.frag"},
                        std::string("#define SET_SURFACE ") + (set_surface ? "1" : "0") +
                            "\n#define TEXTURED " + (textured ? "1" : "0") + "\n"}}),
      lighting(program),
      world_to_clip(program.uniform("u_world_to_clip")),
      base_color(program.uniform("u_base_color")),
      alpha_cutoff(program.uniform("u_alpha_cutoff")),
      camera(program.uniform("u_camera_m")),
      translucency(program.uniform("u_translucency")),
      sheen(program.uniform("u_sheen")),
      fuzz(program.uniform("u_fuzz")),
      self_shadow(program.uniform("u_self_shadow")),
      world_to_self_uv(program.uniform("u_world_to_self_uv")),
      self_texel_uv(program.uniform("u_self_texel_uv")),
      self_offset_m(program.uniform("u_self_offset_m")),
      sun_shadow(program.uniform("u_sun_shadow")),
      world_to_sun_uv(program.uniform("u_world_to_sun_uv")),
      sun_texel_uv(program.uniform("u_sun_texel_uv")),
      sun_offset_m(program.uniform("u_sun_offset_m")),
      sun_region_uv(program.uniform("u_sun_region_uv")),
      set_surface(set_surface),
      textured(textured) {
  program.use();
  set_uniform(program.uniform("u_albedo"), kAlbedoUnit);
  set_uniform(program.uniform("u_self_shadow_map"), kSelfShadowUnit);
  set_uniform(program.uniform("u_sun_shadow_map"),
              set_surface ? kSunShadowUnit : kSetOnlySunShadowUnit);
}

MeshPass::MeshPass()
    : shadow_("shadow",
              {{GL_VERTEX_SHADER, {"shadow.vert"}}, {GL_FRAGMENT_SHADER, {"shadow.frag"}}}),
      shadow_world_to_light_(shadow_.uniform("u_world_to_light_clip")),
      shadow_base_alpha_(shadow_.uniform("u_base_alpha")),
      shadow_use_texture_(shadow_.uniform("u_use_texture")),
      shadow_alpha_cutoff_(shadow_.uniform("u_alpha_cutoff")) {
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

const MeshPass::LitProgram& MeshPass::lit_program(bool set_surface, bool textured) {
  std::optional<LitProgram>& lit = lit_[variant_index(set_surface, textured)];
  if (!lit) lit.emplace(set_surface, textured);
  return *lit;
}

void MeshPass::draw_lit(const GpuModel& model, const scene::FrameDrawList& frame,
                        const FrameConstants& constants, const SelfShadowMap* self_shadow,
                        const SetShadowMaps* set_shadow, int target_height_px) {
  // A variant's uniforms of the frame, set when the frame first uses it.
  std::array<bool, 4> set_up{};
  const auto set_frame_uniforms = [&](const LitProgram& lit) {
    lit.lighting.set(frame, constants);
    set_uniform(lit.world_to_clip, constants.world_to_clip);
    set_uniform(lit.camera, frame.camera.position_m);
    set_uniform(lit.self_shadow, self_shadow != nullptr ? 1 : 0);
    if (self_shadow != nullptr) {
      set_uniform(lit.world_to_self_uv, self_shadow->view.world_to_uv);
      set_uniform(lit.self_texel_uv, 1.0f / static_cast<float>(self_shadow->size_px));
      set_uniform(lit.self_offset_m, kSelfNormalOffsetTexels * self_shadow->view.texel_m);
    }
    set_uniform(lit.sun_shadow, set_shadow != nullptr ? 1 : 0);
    if (set_shadow != nullptr) {
      set_uniform(lit.world_to_sun_uv, set_shadow->world_to_uv);
      set_uniform(lit.sun_texel_uv, 1.0f / static_cast<float>(set_shadow->size_px));
      set_uniform(lit.sun_offset_m, kSelfNormalOffsetTexels * set_shadow->texel_m);
      set_uniform(lit.sun_region_uv, set_shadow->region_uv);
    }
  };
  if (self_shadow != nullptr) {
    glActiveTexture(GL_TEXTURE0 + kSelfShadowUnit);
    glBindTexture(GL_TEXTURE_2D, self_shadow->depth_texture);
  }
  if (set_shadow != nullptr) {
    // The set receives every caster's shadow from the sun's map; a butterfly
    // the set's, its own from the self map.
    glActiveTexture(GL_TEXTURE0 + kSunShadowUnit);
    glBindTexture(GL_TEXTURE_2D, set_shadow->world);
    glActiveTexture(GL_TEXTURE0 + kSetOnlySunShadowUnit);
    glBindTexture(GL_TEXTURE_2D, set_shadow->set_only);
  }
  const LitProgram* bound = nullptr;
  for (const InstanceGroup& group :
       lit_instances_.fill(model, frame, constants.world_to_clip, target_height_px)) {
    const GpuMesh& mesh = InstanceBuffer::mesh_of(model, group);
    const scene::Material& material = model.material(mesh.material);
    const bool textured = material.texture >= 0;
    if (bound == nullptr || bound->set_surface != group.set || bound->textured != textured) {
      bound = &lit_program(group.set, textured);
      bound->program.use();
      if (!std::exchange(set_up[variant_index(group.set, textured)], true))
        set_frame_uniforms(*bound);
    }
    const LitProgram& lit = *bound;
    if (material.double_sided) {
      glDisable(GL_CULL_FACE);
    } else {
      glEnable(GL_CULL_FACE);
    }
    // A mirroring transform (say, one wing reflected from the other) flips the
    // winding, so front faces turn clockwise.
    glFrontFace(group.mirrored ? GL_CW : GL_CCW);
    set_uniform(lit.base_color, material.base_color);
    set_uniform(lit.alpha_cutoff, material.alpha_cutoff);
    const SurfaceLook look = look_of(group.surface);
    set_uniform(lit.translucency, look.translucency);
    set_uniform(lit.sheen, look.sheen);
    set_uniform(lit.fuzz, look.fuzz);
    bind_albedo(model, material);
    lit_instances_.draw(model, group);
  }
  glDisable(GL_CULL_FACE);
  glFrontFace(GL_CCW);
}

}  // namespace papilio::render::detail
