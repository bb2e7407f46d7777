// Depth-only pass from the sun: model meshes into the shadow map.
layout(location = 0) in vec3 a_position_m;
layout(location = 2) in vec2 a_uv;

layout(location = 3) in mat4 a_model_to_world;  // per instance (render/instances.h)
uniform mat4 u_world_to_light_clip;

out vec2 v_uv;

void main() {
  v_uv = a_uv;
  gl_Position = u_world_to_light_clip * (a_model_to_world * vec4(a_position_m, 1.0));
}
