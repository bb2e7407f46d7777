// Every pixel of an opaque frame, as environment.frag, with the sun's shadow
// (PCF) over the region of the shadow map the casters can darken
// (u_region_uv, plus the PCF footprint). Elsewhere the sun is unoccluded.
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
  float lit = 1.0;
  if (inside) {
    // 4 bilinear compare taps = a smooth 3x3-texel PCF footprint (the map has
    // one level, so the branch's derivatives do not matter).
    lit = 0.25 * (textureLod(u_shadow_map, vec3(s.xy + vec2(-0.5, -0.5) * u_shadow_texel, s.z), 0.0) +
                  textureLod(u_shadow_map, vec3(s.xy + vec2(0.5, -0.5) * u_shadow_texel, s.z), 0.0) +
                  textureLod(u_shadow_map, vec3(s.xy + vec2(-0.5, 0.5) * u_shadow_texel, s.z), 0.0) +
                  textureLod(u_shadow_map, vec3(s.xy + vec2(0.5, 0.5) * u_shadow_texel, s.z), 0.0));
  }
  vec3 ground = ground_color(p_m, lit);
  vec3 sky = background(normalize(dir));
  o_color = vec4(display(hit ? ground : sky), 1.0);
}
