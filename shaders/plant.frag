// Tufts and flowers lit as the ground is (the sun and the sky fill on an
// upward normal), fading into the ground's own tone with distance so blades
// thinner than a pixel do not shimmer, then hazed as the ground is. Edges
// blend by coverage (plant.geom): a pixel whose centre lies d pixels inside
// an edge is c = 0.5 + d covered by its half-plane (a one-pixel box filter
// across it), and by the triangle c0 + c1 + c2 - 2, which is c near one edge
// and, between two edges a sliver apart, the sliver's width, not more.
in vec3 v_albedo;
in vec3 v_world_m;
noperspective in vec3 v_edge_px;
uniform vec3 u_camera_m;

out vec4 o_color;

void main() {
  float d = distance(v_world_m, u_camera_m);
  vec3 albedo = mix(v_albedo, vec3(0.11, 0.22, 0.05), smoothstep(3.0, 8.0, d));
  vec3 color = shade(albedo, vec3(0.0, 1.0, 0.0), 1.0);
  color = mix(color, u_sky_horizon, 1.0 - exp(-d / 60.0));
  vec3 half_planes = clamp(0.5 + v_edge_px, 0.0, 1.0);
  float coverage = max(half_planes.x + half_planes.y + half_planes.z - 2.0, 0.0);
  if (coverage <= 0.0) discard;
  o_color = vec4(display(color) * coverage, coverage);  // premultiplied (plant_pass.cpp)
}
