// The ground of the data passes: where this pixel's view segment meets the
// plane (as environment.glsl finds it), its distance, its motion from the
// camera's own (the ground stands still) and the ground's matte id, at the
// ground's depth so the meshes drawn after it hide it. Sky: nothing there.
noperspective in vec4 v_near_h;  // environment.vert
noperspective in vec4 v_far_h;
uniform float u_ground_y_m;
uniform float u_half_extent_m;
uniform vec3 u_camera_m;
uniform mat4 u_world_to_clip;
uniform mat4 u_next_world_to_clip;
uniform vec2 u_viewport_px;
uniform float u_matte_id;

out vec4 o_data;

void main() {
  vec3 near_m = v_near_h.xyz / v_near_h.w;
  vec3 dir = v_far_h.xyz / v_far_h.w - near_m;
  float s = (u_ground_y_m - near_m.y) / dir.y;
  vec3 p = near_m + s * dir;
  bool hit = s >= 0.0 && s <= 1.0 &&
             all(lessThanEqual(abs(p.xz - u_camera_m.xz), vec2(u_half_extent_m)));
  if (!hit) {
    o_data = vec4(1e10, 0.0, 0.0, 0.0);  // Blender's Z for the background
    gl_FragDepth = 1.0;
    return;
  }
  vec4 now = u_world_to_clip * vec4(p, 1.0), next = u_next_world_to_clip * vec4(p, 1.0);
  o_data = vec4(distance(p, u_camera_m), (next.xy / next.w - now.xy / now.w) * 0.5 * u_viewport_px,
                u_matte_id);
  gl_FragDepth = clamp(now.z / now.w * 0.5 + 0.5, 0.0, 1.0);
}
