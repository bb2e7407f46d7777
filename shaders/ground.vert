// A large square on y = ground height, centred under the camera, made from
// gl_VertexID (4-vertex triangle strip, no vertex buffer).
uniform vec2 u_center_xz_m;
uniform float u_half_extent_m;
uniform float u_ground_y_m;
uniform mat4 u_world_to_clip;

out vec3 v_world_m;

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float((gl_VertexID >> 1) & 1)) * 2.0 - 1.0;
  v_world_m = vec3(u_center_xz_m.x + corner.x * u_half_extent_m, u_ground_y_m,
                   u_center_xz_m.y + corner.y * u_half_extent_m);
  gl_Position = u_world_to_clip * vec4(v_world_m, 1.0);
}
