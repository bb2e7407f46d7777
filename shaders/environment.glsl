// Ground and sky, ray cast per pixel (prepended after lighting.glsl). Each
// pixel's view segment runs from the near plane to the far plane; where it
// meets the plane y = ground height the pixel shows the ground (a checker,
// box-filtered so it does not shimmer, fading into the horizon colour with
// distance so it meets the sky), elsewhere the sky gradient. One pass, no
// depth buffer, no overdraw: the same pixels a ground quad clipped to the
// view frustum plus a far-plane sky would give.
noperspective in vec4 v_near_h;  // environment.vert
noperspective in vec4 v_far_h;
uniform float u_ground_y_m;
uniform float u_half_extent_m;   // the ground is a square this far around the camera
uniform float u_tile_m;
uniform vec3 u_ground_a;
uniform vec3 u_ground_b;
uniform vec3 u_camera_m;
uniform float u_fade_start_m;
uniform float u_fade_end_m;

// The world point where this pixel's view segment meets the ground (clamped
// to the segment when it misses, so derivatives stay finite), the segment's
// direction, and whether it hits.
bool ground_hit(out vec3 p_m, out vec3 dir) {
  vec3 near_m = v_near_h.xyz / v_near_h.w;
  dir = v_far_h.xyz / v_far_h.w - near_m;
  float s = (u_ground_y_m - near_m.y) / dir.y;
  p_m = near_m + clamp(s, 0.0, 1.0) * dir;
  return s >= 0.0 && s <= 1.0 &&
         all(lessThanEqual(abs(p_m.xz - u_camera_m.xz), vec2(u_half_extent_m)));
}

// Fraction of the box [p - w/2, p + w/2] that lies on odd checker cells.
float filtered_checker(vec2 p) {
  vec2 w = max(fwidth(p), vec2(1e-4));
  vec2 i = 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
  return 0.5 - 0.5 * i.x * i.y;
}

// Call from uniform control flow (fwidth).
vec3 ground_color(vec3 p_m, float sun_visibility) {
  vec3 albedo = mix(u_ground_a, u_ground_b, filtered_checker(p_m.xz / u_tile_m));
  vec3 color = shade(albedo, vec3(0.0, 1.0, 0.0), sun_visibility);
  float fade = smoothstep(u_fade_start_m, u_fade_end_m, distance(p_m, u_camera_m));
  return mix(color, u_sky_horizon, fade);
}
