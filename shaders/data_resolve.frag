// Resolves the multisampled data target. A sample no mesh or plant covered
// sees the ground (where this pixel's view segment meets the plane, as
// environment.glsl finds it: its distance, its motion from the camera's own
// since the ground stands still, the ground's matte id) or the sky; so the
// ground costs no pass of its own. Distance and motion come from sample 0
// (unfiltered, as Blender's Z and Vector); the Cryptomatte ranks from all
// samples: each matte id's share, highest first (ties: the id met first),
// six ranks as (id, coverage) pairs in three targets.
//
// Every loop runs a constant count, so the compiler unrolls it and the
// arrays stay in registers: llvmpipe turns a dynamic index into a gather.
const int kMaxSamples = 8;

noperspective in vec4 v_near_h;  // environment.vert
noperspective in vec4 v_far_h;
uniform sampler2DMS u_data;
uniform int u_samples;
uniform bool u_ground;  // false: a transparent render, no ground
uniform float u_ground_y_m;
uniform float u_half_extent_m;
uniform vec3 u_camera_m;
uniform mat4 u_world_to_clip;
uniform mat4 u_next_world_to_clip;
uniform vec2 u_viewport_px;
uniform float u_ground_matte_id;

layout(location = 0) out vec4 o_depth_motion;
layout(location = 1) out vec4 o_ranks01;
layout(location = 2) out vec4 o_ranks23;
layout(location = 3) out vec4 o_ranks45;

vec4 ground_or_sky() {
  const vec4 sky = vec4(1e10, 0.0, 0.0, 0.0);  // Blender's Z for the background
  if (!u_ground) return sky;
  vec3 near_m = v_near_h.xyz / v_near_h.w;
  vec3 dir = v_far_h.xyz / v_far_h.w - near_m;
  float s = (u_ground_y_m - near_m.y) / dir.y;
  vec3 p = near_m + s * dir;
  bool hit = s >= 0.0 && s <= 1.0 &&
             all(lessThanEqual(abs(p.xz - u_camera_m.xz), vec2(u_half_extent_m)));
  if (!hit) return sky;
  vec4 now = u_world_to_clip * vec4(p, 1.0), next = u_next_world_to_clip * vec4(p, 1.0);
  return vec4(distance(p, u_camera_m), (next.xy / next.w - now.xy / now.w) * 0.5 * u_viewport_px,
              u_ground_matte_id);
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 ground = ground_or_sky();
  vec4 first = texelFetch(u_data, px, 0);
  o_depth_motion = vec4(first.w == 0.0 ? ground.xyz : first.xyz, 0.0);

  float ids[kMaxSamples];
  for (int i = 0; i < kMaxSamples; ++i) {
    float id = i < u_samples ? texelFetch(u_data, px, i).w : 0.0;
    ids[i] = id == 0.0 && i < u_samples ? ground.w : id;  // 0: nothing there
  }
  // An id's first sample leads it and carries its count; its rank counts the
  // leads ahead of it: more samples, or as many and met earlier.
  float counts[kMaxSamples];
  bool leads[kMaxSamples];
  for (int i = 0; i < kMaxSamples; ++i) {
    counts[i] = 0.0;
    leads[i] = ids[i] != 0.0;
    for (int j = 0; j < kMaxSamples; ++j) {
      if (ids[j] == ids[i]) counts[i] += 1.0;
      if (j < i && ids[j] == ids[i]) leads[i] = false;
    }
  }
  float r[12];
  for (int k = 0; k < 12; ++k) r[k] = 0.0;
  for (int i = 0; i < kMaxSamples; ++i) {
    int rank = 0;
    for (int j = 0; j < kMaxSamples; ++j)
      if (leads[j] && (counts[j] > counts[i] || (counts[j] == counts[i] && j < i))) ++rank;
    for (int k = 0; k < 6; ++k)
      if (leads[i] && rank == k) {
        r[2 * k] = ids[i];
        r[2 * k + 1] = counts[i] / float(u_samples);
      }
  }
  o_ranks01 = vec4(r[0], r[1], r[2], r[3]);
  o_ranks23 = vec4(r[4], r[5], r[6], r[7]);
  o_ranks45 = vec4(r[8], r[9], r[10], r[11]);
}
