// Model meshes (butterfly body and wings) into the main colour pass.
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
// Per instance (render/instances.h): one draw covers every butterfly.
layout(location = 3) in mat4 a_model_to_world;
layout(location = 7) in mat3 a_normal_to_world;
layout(location = 10) in vec3 a_tint;

uniform mat4 u_world_to_clip;

out vec3 v_normal;
out vec2 v_uv;
out vec3 v_world_m;
flat out vec3 v_tint;

void main() {
  v_normal = a_normal_to_world * a_normal;
  v_tint = a_tint;
  v_uv = a_uv;
  vec4 world = a_model_to_world * vec4(a_position_m, 1.0);
  v_world_m = world.xyz;
  gl_Position = u_world_to_clip * world;
}
