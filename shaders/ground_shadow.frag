// The ground again, with the sun's shadow (PCF), only over the region of the
// shadow map the casters can darken (u_region_uv, plus the PCF footprint);
// drawn after environment.frag under a scissor box around that region.
// Elsewhere the sun is unoccluded, so environment.frag's colour stands.
uniform mat4 u_world_to_shadow_uv;  // world -> [0,1]^3 shadow texture coordinates
uniform sampler2DShadow u_shadow_map;
uniform vec2 u_shadow_texel;
uniform vec4 u_region_uv;           // (min u, min v, max u, max v)

out vec4 o_color;

void main() {
  vec3 p_m, dir;
  bool hit = ground_hit(p_m, dir);
  vec3 s = (u_world_to_shadow_uv * vec4(p_m, 1.0)).xyz;
  bool inside = hit && all(greaterThanEqual(s.xy, u_region_uv.xy)) &&
                all(lessThanEqual(s.xy, u_region_uv.zw));
  // 4 bilinear compare taps = a smooth 3x3-texel PCF footprint.
  float lit = 0.0;
  lit += texture(u_shadow_map, vec3(s.xy + vec2(-0.5, -0.5) * u_shadow_texel, s.z));
  lit += texture(u_shadow_map, vec3(s.xy + vec2(0.5, -0.5) * u_shadow_texel, s.z));
  lit += texture(u_shadow_map, vec3(s.xy + vec2(-0.5, 0.5) * u_shadow_texel, s.z));
  lit += texture(u_shadow_map, vec3(s.xy + vec2(0.5, 0.5) * u_shadow_texel, s.z));
  vec3 color = ground_color(p_m, lit * 0.25);
  if (!inside) discard;
  o_color = vec4(display(color), 1.0);
}
