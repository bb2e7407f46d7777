// Shared lighting, prepended to fragment shaders that shade surfaces.
// Everything is linear RGB; the sRGB framebuffer encodes on write.

uniform vec3 u_sun_dir;        // unit vector towards the sun, world space
uniform vec3 u_sun_radiance;   // colour * intensity
uniform float u_ambient;       // sky fill strength
uniform vec3 u_sky_zenith;
uniform vec3 u_sky_horizon;

// Sky colour seen along a world direction: horizon below, zenith straight up.
vec3 sky_color(vec3 dir) {
  float up = clamp(dir.y, 0.0, 1.0);
  return mix(u_sky_horizon, u_sky_zenith, sqrt(up));
}

// Lambert sun (energy-conserving 1/pi) plus a hemisphere sky fill.
vec3 shade(vec3 albedo, vec3 n, float sun_visibility) {
  float n_dot_l = max(dot(n, u_sun_dir), 0.0);
  vec3 fill = u_ambient * mix(u_sky_horizon, u_sky_zenith, 0.5 + 0.5 * n.y);
  return albedo * (u_sun_radiance * (n_dot_l * sun_visibility / 3.14159265) + fill);
}
