// Zenith-to-horizon gradient by view direction, from the inverse view-projection.
in vec2 v_ndc;

uniform mat4 u_clip_to_world;

out vec4 o_color;

void main() {
  vec4 near_p = u_clip_to_world * vec4(v_ndc, -1.0, 1.0);
  vec4 far_p = u_clip_to_world * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far_p.xyz / far_p.w - near_p.xyz / near_p.w);
  o_color = vec4(sky_color(dir), 1.0);
}
