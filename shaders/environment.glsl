// Ground and sky, ray cast per pixel (prepended after lighting.glsl). Each
// pixel's view segment runs from the near plane to the far plane; where it
// meets the plane y = ground height the pixel shows the ground (a checker,
// box-filtered so it does not shimmer, fading into the horizon colour with
// distance so it meets the sky), elsewhere the sky gradient. No depth buffer,
// no overdraw: the same pixels a ground quad clipped to the view frustum plus
// a far-plane sky would give.
//
// STYLE (environment.style: 0 checker, 1 meadow, 2 studio, 3 none) is a #define, one
// program a style: llvmpipe runs both sides of every branch under a mask, so
// a uniform's branches would cost every style's code on every pixel.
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
vec3 view_near_m() { return v_near_h.xyz / v_near_h.w; }
vec3 view_segment() { return v_far_h.xyz / v_far_h.w - view_near_m(); }
bool ground_hit(out vec3 p_m, out vec3 dir) {
  vec3 near_m = view_near_m();
  dir = view_segment();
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

// Value noise on a lattice (a hash per corner, smooth interpolation), in [0, 1].
float hash2(vec2 c) { return fract(sin(dot(c, vec2(127.1, 311.7))) * 43758.5453); }
float value_noise(vec2 p) {
  vec2 c = floor(p), f = fract(p);
  vec2 u = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash2(c), hash2(c + vec2(1, 0)), u.x), mix(hash2(c + vec2(0, 1)), hash2(c + vec2(1)), u.x),
             u.y);
}

// Grass seen from above: patches (2 m), clumps (25 cm) and blades (3 cm) of
// value noise, each octave faded out as it shrinks below a pixel (fwidth), so
// the ground reads motion near the camera and does not shimmer far away.
float grass(vec2 p_m) {
  float sum = 0.0, weight = 0.0;
  float scale = 0.5;
  for (int octave = 0; octave < 6; ++octave) {
    vec2 q = p_m * scale;
    float keep = 1.0 - smoothstep(0.35, 0.7, length(fwidth(q)));
    sum += keep * value_noise(q + float(octave) * 17.0);
    weight += keep;
    scale *= 2.4;
  }
  return weight > 0.0 ? sum / weight : 0.5;
}

// Call from uniform control flow (fwidth).
vec3 ground_albedo(vec3 p_m) {
#if STYLE == 1
  float g = grass(p_m.xz);
  // Dark clumps to sunlit tips, with a little straw in the lightest.
  vec3 albedo = mix(vec3(0.05, 0.13, 0.03), vec3(0.17, 0.32, 0.07), g);
  return mix(albedo, vec3(0.33, 0.31, 0.12), smoothstep(0.72, 0.95, g) * 0.5);
#elif STYLE == 2
  return vec3(0.55);  // the studio's seamless floor
#else
  return mix(u_ground_a, u_ground_b, filtered_checker(p_m.xz / u_tile_m));
#endif
}

// The studio's floor, lit, as it meets the backdrop: the two are one colour
// there, so the cyclorama has no horizon line.
vec3 studio_wall() { return shade(vec3(0.55), vec3(0.0, 1.0, 0.0), 1.0); }

// Aerial perspective: the air between camera and ground scatters the sky's
// colour in (exponential in distance); the checker keeps its old linear fade.
vec3 with_air(vec3 color, float distance_m) {
#if STYLE == 0
  return mix(color, u_sky_horizon, smoothstep(u_fade_start_m, u_fade_end_m, distance_m));
#elif STYLE == 2
  return mix(color, studio_wall(), 1.0 - exp(-distance_m / 25.0));
#else
  return mix(color, u_sky_horizon, 1.0 - exp(-distance_m / 60.0));
#endif
}

vec3 ground_color(vec3 p_m, float sun_visibility) {
  vec3 color = shade(ground_albedo(p_m), vec3(0.0, 1.0, 0.0), sun_visibility);
  return with_air(color, distance(p_m, u_camera_m));
}

// The sky along a view direction: the gradient, with a sun disk and its glow
// (meadow), or the studio's backdrop.
vec3 background(vec3 dir) {
#if STYLE == 2
  return studio_wall() * mix(1.0, 0.3, clamp(1.5 * dir.y, 0.0, 1.0));
#else
  vec3 sky = sky_color(dir);
#if STYLE == 1 || STYLE == 3
  float c = dot(dir, u_sun_dir);
  sky += u_sun_radiance * (0.02 * pow(max(c, 0.0), 64.0) + 8.0 * smoothstep(0.99985, 0.99995, c));
#endif
  return sky;
#endif
}
