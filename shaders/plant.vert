// The meadow's tufts and flowers (scene/meadow_plants.h), instanced: one
// model holding both shapes; a vertex of the other kind's shape collapses.
layout(location = 0) in vec3 a_position;  // in units of the plant's height
layout(location = 1) in vec2 a_part;      // x: kind (0 tuft, 1 flower), y: takes the tint
layout(location = 2) in vec4 a_place;     // x, z (m), turn (rad), height (m)
layout(location = 3) in vec4 a_tint;      // rgb; w: the instance's kind
layout(location = 4) in vec3 a_corner;    // barycentric corner of its triangle

uniform mat4 u_world_to_clip;
uniform float u_ground_y_m;

out vec3 g_albedo;  // to plant.geom
out vec3 g_world_m;
out vec3 g_corner;

void main() {
  if (abs(a_part.x - a_tint.w) > 0.5) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);  // outside the clip volume: not drawn
    g_albedo = vec3(0.0);
    g_world_m = vec3(0.0);
    g_corner = vec3(0.0);
    return;
  }
  float c = cos(a_place.z), s = sin(a_place.z);
  vec3 p = a_position * a_place.w;
  vec3 world = vec3(a_place.x + c * p.x + s * p.z, u_ground_y_m + p.y, a_place.y - s * p.x + c * p.z);
  g_world_m = world;
  g_corner = a_corner;
  g_albedo = a_part.y > 0.5 ? a_tint.rgb : vec3(0.08, 0.20, 0.04);  // stems are green
  gl_Position = u_world_to_clip * vec4(world, 1.0);
}
