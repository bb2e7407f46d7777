// The EXR data passes (data_pass.h): each model mesh where it is now, where
// it was one frame earlier and where it will be one frame later, for
// distance, motion and matte id.
layout(location = 0) in vec3 a_position_m;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model_to_world;
uniform mat4 u_previous_model_to_world;
uniform mat4 u_next_model_to_world;
uniform mat4 u_world_to_clip;
uniform mat4 u_previous_world_to_clip;
uniform mat4 u_next_world_to_clip;

out vec3 v_world_m;
out vec2 v_uv;
out vec4 v_clip_now;  // clip coordinates are linear over the triangle, so
out vec4 v_clip_previous;  // perspective-correct interpolation keeps them exact
out vec4 v_clip_next;

void main() {
  vec4 world = u_model_to_world * vec4(a_position_m, 1.0);
  v_world_m = world.xyz;
  v_uv = a_uv;
  v_clip_now = u_world_to_clip * world;
  v_clip_previous =
      u_previous_world_to_clip * (u_previous_model_to_world * vec4(a_position_m, 1.0));
  v_clip_next = u_next_world_to_clip * (u_next_model_to_world * vec4(a_position_m, 1.0));
  gl_Position = v_clip_now;
}
