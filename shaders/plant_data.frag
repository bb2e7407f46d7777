// The meadow's plants in the EXR data passes: camera distance, motion (they
// stand still, so the camera's own) and the ground's matte id: they belong to
// the ground for a compositor's picks. Drawn without plant.geom's growth;
// their coverage comes from the MSAA samples, as the meshes' does.
in vec3 v_albedo;
in vec3 v_world_m;
noperspective in vec3 v_edge_px;

uniform vec3 u_camera_m;
uniform mat4 u_world_to_clip;
uniform mat4 u_next_world_to_clip;
uniform vec2 u_viewport_px;
uniform float u_matte_id;

out vec4 o_data;

void main() {
  vec4 now = u_world_to_clip * vec4(v_world_m, 1.0);
  vec4 next = u_next_world_to_clip * vec4(v_world_m, 1.0);
  o_data = vec4(distance(v_world_m, u_camera_m),
                (next.xy / next.w - now.xy / now.w) * 0.5 * u_viewport_px, u_matte_id);
}
