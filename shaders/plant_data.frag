// The meadow's plants in the EXR data passes (data_sample.glsl): they stand
// still, so their motion is the camera's own; the ground's matte id: they
// belong to the ground for a compositor's picks. Drawn without plant.geom's
// growth; their coverage comes from the MSAA samples, as the meshes' does.
in vec3 v_albedo;
in vec3 v_world_m;
noperspective in vec3 v_edge_px;

uniform vec3 u_camera_m;
uniform mat4 u_world_to_clip;
uniform mat4 u_previous_world_to_clip;
uniform mat4 u_next_world_to_clip;
uniform vec2 u_viewport_px;
uniform float u_matte_id;

out uvec4 o_data;

void main() {
  vec4 world = vec4(v_world_m, 1.0);
  vec4 now = u_world_to_clip * world;
  o_data = data_sample(distance(v_world_m, u_camera_m),
                       motion_px(now, u_next_world_to_clip * world, u_viewport_px),
                       motion_px(u_previous_world_to_clip * world, now, u_viewport_px),
                       u_matte_id);
}
