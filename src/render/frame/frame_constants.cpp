#include "render/frame/frame_constants.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.h"

namespace papilio::render::detail {
namespace {

std::string vec_text(const glm::vec3& v) {
  return "(" + std::to_string(v.x) + ", " + std::to_string(v.y) + ", " + std::to_string(v.z) + ")";
}

void validate(const scene::FrameDrawList& frame, int mesh_count) {
  for (std::size_t i = 0; i < frame.items.size(); ++i) {
    const int mesh = frame.items[i].mesh;
    if (mesh < 0 || mesh >= mesh_count) {
      throw InputError("draw item " + std::to_string(i) + " uses mesh " + std::to_string(mesh) +
                       "; the model has meshes 0.." + std::to_string(mesh_count - 1));
    }
  }
  const glm::vec3 sun = frame.sun.direction_to_sun;
  if (!(glm::dot(sun, sun) > 1e-12f) || !std::isfinite(glm::dot(sun, sun))) {
    throw InputError("sun direction_to_sun " + vec_text(sun) + " must be finite and non-zero");
  }
  if (!(frame.environment.ground_tile_m > 0.0f)) {
    throw InputError("environment ground_tile_m " +
                     std::to_string(frame.environment.ground_tile_m) + " must be > 0 m");
  }
  if (!(frame.shadow_radius_m > 0.0f)) {
    throw InputError("shadow_radius_m " + std::to_string(frame.shadow_radius_m) + " must be > 0 m");
  }
  if (!frame.trail.points_m.empty() && !(frame.trail.width_px > 0.0f)) {
    throw InputError("trail width_px " + std::to_string(frame.trail.width_px) + " must be > 0 px");
  }
}

// Orthographic sun view centred on the focus, its centre snapped to whole
// shadow texels so the shadow edge does not crawl as the focus moves.
glm::mat4 sun_world_to_clip(const scene::FrameDrawList& frame, const glm::vec3& sun_dir,
                            int map_size_px) {
  const float radius_m = frame.shadow_radius_m;
  // Depth range generous enough for casters well above the ground.
  const float depth_half_m = std::fmax(2.0f * radius_m, 50.0f);
  const glm::vec3 up = std::fabs(sun_dir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  // Rotation-only view (eye on the unit sun direction, looking at the origin)
  // so world positions map to fixed texels; the window then moves in texel steps.
  const glm::mat4 view = glm::lookAt(sun_dir, glm::vec3(0.0f), up);
  const float texel_m = 2.0f * radius_m / static_cast<float>(map_size_px);
  const glm::vec4 focus = view * glm::vec4(frame.shadow_focus_m, 1.0f);
  const float cx = std::round(focus.x / texel_m) * texel_m;
  const float cy = std::round(focus.y / texel_m) * texel_m;
  // View space looks down -z: the focus sits at distance -focus.z.
  const glm::mat4 projection =
      glm::ortho(cx - radius_m, cx + radius_m, cy - radius_m, cy + radius_m,
                 -focus.z - depth_half_m, -focus.z + depth_half_m);
  return projection * view;
}

}  // namespace

FrameConstants prepare_frame(const scene::FrameDrawList& frame, int mesh_count,
                             int shadow_map_size_px) {
  validate(frame, mesh_count);
  FrameConstants c;
  c.world_to_clip = frame.camera.projection * frame.camera.view;
  c.clip_to_world = glm::inverse(c.world_to_clip);
  c.sun_dir = glm::normalize(frame.sun.direction_to_sun);
  c.sun_radiance = frame.sun.color_linear * frame.sun.intensity;
  // Shadows fall on the ground and the set; there is no ground when
  // transparent or with style none.
  c.ground =
      !frame.environment.transparent && frame.environment.style != scene::EnvironmentStyle::none;
  c.shadows = c.ground && frame.environment.shadows && !frame.items.empty();
  c.has_set = std::any_of(frame.items.begin(), frame.items.end(),
                          [](const scene::DrawItem& i) { return i.part == scene::ModelPart::set; });
  c.set_shadows = frame.environment.shadows && c.has_set;
  if (c.sun_map()) {
    c.world_to_light_clip = sun_world_to_clip(frame, c.sun_dir, shadow_map_size_px);
    const glm::mat4 to_uv = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) *
                            glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    c.world_to_shadow_uv = to_uv * c.world_to_light_clip;
  }
  return c;
}

LightingUniforms::LightingUniforms(const ShaderProgram& program)
    : sun_dir(program.uniform("u_sun_dir")),
      sun_radiance(program.uniform("u_sun_radiance")),
      ambient(program.uniform("u_ambient")),
      sky_zenith(program.uniform("u_sky_zenith")),
      sky_horizon(program.uniform("u_sky_horizon")),
      exposure(program.uniform("u_exposure")),
      filmic(program.uniform("u_filmic")),
      extra_dir(program.uniform("u_extra_dir")),
      extra_radiance(program.uniform("u_extra_radiance")) {}

void LightingUniforms::set(const scene::FrameDrawList& frame,
                           const FrameConstants& constants) const {
  set_uniform(sun_dir, constants.sun_dir);
  set_uniform(sun_radiance, constants.sun_radiance);
  set_uniform(ambient, frame.sun.ambient);
  set_uniform(sky_zenith, frame.environment.sky_zenith_linear);
  set_uniform(sky_horizon, frame.environment.sky_horizon_linear);
  set_uniform(exposure, std::exp2(frame.environment.exposure_ev));
  set_uniform(filmic, frame.environment.filmic ? 1 : 0);
  std::array<glm::vec3, 2> dirs, radiances;
  for (std::size_t i = 0; i < 2; ++i) {
    dirs[i] = frame.extra_lights[i].direction_to_light;
    radiances[i] = frame.extra_lights[i].radiance_linear;
  }
  glUniform3fv(extra_dir, 2, &dirs[0][0]);
  glUniform3fv(extra_radiance, 2, &radiances[0][0]);
}

}  // namespace papilio::render::detail
