// Checker ground (box-filtered so it does not shimmer), sun shadow with PCF,
// fading into the horizon colour with distance so it meets the sky.
in vec3 v_world_m;

uniform float u_tile_m;
uniform vec3 u_ground_a;
uniform vec3 u_ground_b;
uniform vec3 u_camera_m;
uniform float u_fade_start_m;
uniform float u_fade_end_m;
uniform bool u_shadows;
uniform mat4 u_world_to_shadow_uv;  // world -> [0,1]^3 shadow texture coordinates
uniform sampler2DShadow u_shadow_map;
uniform vec2 u_shadow_texel;

out vec4 o_color;

// Fraction of the box [p - w/2, p + w/2] that lies on odd checker cells.
float filtered_checker(vec2 p) {
  vec2 w = max(fwidth(p), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  return 0.5 - 0.5 * i.x * i.y;
}

float sun_visibility() {
  if (!u_shadows) return 1.0;
  vec4 s = u_world_to_shadow_uv * vec4(v_world_m, 1.0);
  if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 1.0;
  // 4 bilinear compare taps = a smooth 3x3-texel PCF footprint.
  float lit = 0.0;
  lit += texture(u_shadow_map, vec3(s.xy + vec2(-0.5, -0.5) * u_shadow_texel, s.z));
  lit += texture(u_shadow_map, vec3(s.xy + vec2(0.5, -0.5) * u_shadow_texel, s.z));
  lit += texture(u_shadow_map, vec3(s.xy + vec2(-0.5, 0.5) * u_shadow_texel, s.z));
  lit += texture(u_shadow_map, vec3(s.xy + vec2(0.5, 0.5) * u_shadow_texel, s.z));
  return lit * 0.25;
}

void main() {
  vec3 albedo = mix(u_ground_a, u_ground_b, filtered_checker(v_world_m.xz / u_tile_m));
  vec3 color = shade(albedo, vec3(0.0, 1.0, 0.0), sun_visibility());
  float fade = smoothstep(u_fade_start_m, u_fade_end_m, distance(v_world_m, u_camera_m));
  o_color = vec4(mix(color, u_sky_horizon, fade), 1.0);
}
