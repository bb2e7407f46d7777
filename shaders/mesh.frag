// Lit, textured, alpha-cut, optionally double-sided material.
//
// SET_SURFACE and TEXTURED are #defines, one program a variant (mesh_pass.h):
// llvmpipe runs both sides of a uniform's branch under a mask, so without
// them the set would pay on every pixel for the wings' self-shadow, sheen and
// translucency, and an untextured material for a texture fetch (the garden's
// lit pass: 85 against 60 ms a frame).
in vec3 v_normal;
in vec2 v_uv;
in vec3 v_world_m;
flat in vec3 v_tint;  // the instance's, multiplies the material

uniform vec4 u_base_color;     // linear RGB + alpha
#if TEXTURED
uniform sampler2D u_albedo;    // GL_SRGB8_ALPHA8: sampling returns linear
#endif
uniform float u_alpha_cutoff;
uniform vec3 u_camera_m;
#if !SET_SURFACE
uniform float u_translucency;  // wing: sunlight through from behind
uniform float u_sheen;         // wing: scales scattering at grazing view
uniform float u_fuzz;          // body: hairs brightening the rim
// The model's shadow on itself (self_shadow.h): wings onto the body. The set
// has none: the sun's map holds the butterflies' shadow on it.
uniform bool u_self_shadow;
uniform mat4 u_world_to_self_uv;
uniform sampler2DShadow u_self_shadow_map;
uniform float u_self_texel_uv;
uniform float u_self_offset_m;  // lookup pushed this far off the surface, sunwards
#endif

// The sun's map over the ground and the set (render/mesh_pass.h): for the
// set every caster's depth, for a butterfly the set's alone.
uniform bool u_sun_shadow;
uniform mat4 u_world_to_sun_uv;
uniform sampler2DShadow u_sun_shadow_map;
uniform float u_sun_texel_uv;
uniform float u_sun_offset_m;
uniform vec4 u_sun_region_uv;  // the texels drawn this frame; lit outside them

// 1 where the sun's map sees this point, 0 where something nearer the sun hides it.
float set_visibility(vec3 sunward) {
  if (!u_sun_shadow) return 1.0;
  vec3 s = (u_world_to_sun_uv * vec4(v_world_m + sunward * u_sun_offset_m, 1.0)).xyz;
  if (any(lessThan(s.xy, u_sun_region_uv.xy)) || any(greaterThan(s.xy, u_sun_region_uv.zw)))
    return 1.0;
  float t = 0.5 * u_sun_texel_uv;
  float lit = texture(u_sun_shadow_map, vec3(s.xy + vec2(-t, -t), s.z));
  lit += texture(u_sun_shadow_map, vec3(s.xy + vec2(t, -t), s.z));
  lit += texture(u_sun_shadow_map, vec3(s.xy + vec2(-t, t), s.z));
  lit += texture(u_sun_shadow_map, vec3(s.xy + vec2(t, t), s.z));
  return 0.25 * lit;
}

// 1 where the sun reaches this point, 0 where the model itself hides it.
float sun_visibility(vec3 n) {
  // Off the sheet on the sun's side, so a wing does not shadow its own far face.
  vec3 sunward = dot(n, u_sun_dir) >= 0.0 ? n : -n;
  float set = set_visibility(sunward);
#if SET_SURFACE
  return set;
#else
  if (!u_self_shadow) return set;
  vec3 s = (u_world_to_self_uv * vec4(v_world_m + sunward * u_self_offset_m, 1.0)).xyz;
  // 4 bilinear compare taps = a smooth 3x3-texel PCF footprint, as on the ground.
  float t = 0.5 * u_self_texel_uv;
  float lit = texture(u_self_shadow_map, vec3(s.xy + vec2(-t, -t), s.z));
  lit += texture(u_self_shadow_map, vec3(s.xy + vec2(t, -t), s.z));
  lit += texture(u_self_shadow_map, vec3(s.xy + vec2(-t, t), s.z));
  lit += texture(u_self_shadow_map, vec3(s.xy + vec2(t, t), s.z));
  return set * (0.25 * lit);
#endif
}

// Beyond shade()'s Lambert and sky: n faces the viewer, v points to it.
vec3 shade_surface(vec3 albedo, vec3 n, vec3 v) {
  float sun = sun_visibility(n);
  vec3 color = shade(albedo, n, sun);
#if SET_SURFACE
  return color;
#else
  vec3 fill = u_ambient * mix(u_sky_horizon, u_sky_zenith, 0.5 + 0.5 * n.y);
  // Sun on the far side of a thin wing: its pattern shows through, tinted by itself.
  float behind = max(-dot(n, u_sun_dir), 0.0);
  color += u_translucency * albedo * u_sun_radiance * (sun * behind / 3.14159265);
  for (int i = 0; i < 2; ++i)  // the studio's rim glows through the wings too
    color += u_translucency * albedo * u_extra_radiance[i] *
             (max(-dot(n, u_extra_dir[i]), 0.0) / 3.14159265);
  // A soft grazing lobe (Fresnel-like), lit by sun and sky.
  float grazing = pow(1.0 - abs(dot(n, v)), 5.0);
  float lit = max(dot(n, u_sun_dir), 0.0);
  color += u_sheen * grazing * (u_sun_radiance * (sun * lit / 3.14159265) + fill);
  // Fur: the silhouette's rim catches light.
  float rim = pow(1.0 - abs(dot(n, v)), 2.0);
  color += u_fuzz * rim * albedo * (0.5 * sun * u_sun_radiance / 3.14159265 + fill);
  return color;
#endif
}

out vec4 o_color;

void main() {
  vec4 color = u_base_color;
#if TEXTURED
  color *= texture(u_albedo, v_uv);
#endif
  color.rgb *= v_tint;
  if (color.a < u_alpha_cutoff) discard;
  float len = length(v_normal);
  vec3 n = len > 1e-8 ? v_normal / len : vec3(0.0, 1.0, 0.0);
  // A double-sided surface seen from behind is lit as its back face.
  if (!gl_FrontFacing) n = -n;
  // Alpha-cut surfaces are opaque where kept: alpha 1 keeps straight-alpha output exact.
  vec3 v = normalize(u_camera_m - v_world_m);
  o_color = vec4(display(shade_surface(color.rgb, n, v)), 1.0);
}
