// Flight-path trail: world-space polyline points.
layout(location = 0) in vec3 a_position_m;

uniform mat4 u_world_to_clip;

void main() { gl_Position = u_world_to_clip * vec4(a_position_m, 1.0); }
