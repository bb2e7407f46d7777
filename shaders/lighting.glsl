// Shared lighting, prepended to fragment shaders that shade surfaces.
// Everything is linear RGB (scene radiance) until display(): exposure, then a
// filmic tone curve to display-linear; the sRGB framebuffer encodes on write.

uniform vec3 u_sun_dir;        // unit vector towards the sun, world space
uniform vec3 u_sun_radiance;   // colour * intensity
uniform float u_ambient;       // sky fill strength
uniform vec3 u_sky_zenith;
uniform vec3 u_sky_horizon;
uniform float u_exposure;      // 2^EV (render.exposure_ev)
uniform bool u_filmic;         // render.tone_curve: "filmic", or "none" (scene-linear, clipped)
uniform vec3 u_extra_dir[2];       // the studio's fill and rim (unit, towards the light)
uniform vec3 u_extra_radiance[2];  // zero outside the studio

// Narkowicz's fit of the ACES filmic curve (2015): a toe, a shoulder that
// rolls highlights off instead of clipping them.
vec3 filmic(vec3 x) {
  return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

// Scene radiance to the display's linear value, for every shaded output.
// The fit's own pre-exposure, 0.6, keeps 0 EV near the untoned image in the
// mid-tones (mid grey 0.18 -> 0.14) while the sky and sunlit wings roll off.
vec3 display(vec3 radiance) {
  return u_filmic ? filmic(0.6 * u_exposure * radiance) : u_exposure * radiance;
}

// Sky colour seen along a world direction: horizon below, zenith straight up.
vec3 sky_color(vec3 dir) {
  float up = clamp(dir.y, 0.0, 1.0);
  return mix(u_sky_horizon, u_sky_zenith, sqrt(up));
}

// Lambert sun (energy-conserving 1/pi) plus a hemisphere sky fill, plus the
// studio's unshadowed fill and rim lights.
vec3 shade(vec3 albedo, vec3 n, float sun_visibility) {
  float n_dot_l = max(dot(n, u_sun_dir), 0.0);
  vec3 fill = u_ambient * mix(u_sky_horizon, u_sky_zenith, 0.5 + 0.5 * n.y);
  vec3 color = albedo * (u_sun_radiance * (n_dot_l * sun_visibility / 3.14159265) + fill);
  for (int i = 0; i < 2; ++i)
    color += albedo * u_extra_radiance[i] * (max(dot(n, u_extra_dir[i]), 0.0) / 3.14159265);
  return color;
}
