// Tufts and flowers lit as the ground is (the sun and the sky fill on an
// upward normal), fading into the ground's own tone with distance so blades
// thinner than a pixel do not shimmer, then hazed as the ground is.
in vec3 v_albedo;
in vec3 v_world_m;
uniform vec3 u_camera_m;

out vec4 o_color;

void main() {
  float d = distance(v_world_m, u_camera_m);
  vec3 albedo = mix(v_albedo, vec3(0.11, 0.22, 0.05), smoothstep(3.0, 8.0, d));
  vec3 color = shade(albedo, vec3(0.0, 1.0, 0.0), 1.0);
  color = mix(color, u_sky_horizon, 1.0 - exp(-d / 60.0));
  o_color = vec4(display(color), 1.0);
}
