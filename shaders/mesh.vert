// Model meshes (butterfly body and wings) into the main colour pass.
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

uniform mat4 u_model_to_world;
uniform mat3 u_normal_to_world;
uniform mat4 u_world_to_clip;

out vec3 v_normal;
out vec2 v_uv;
out vec3 v_world_m;

void main() {
  v_normal = u_normal_to_world * a_normal;
  v_uv = a_uv;
  vec4 world = u_model_to_world * vec4(a_position_m, 1.0);
  v_world_m = world.xyz;
  gl_Position = u_world_to_clip * world;
}
