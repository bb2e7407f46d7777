// Resolves the multisampled data target. A sample no mesh or plant covered
// sees the ground (where this pixel's view segment meets the plane, as
// environment.glsl finds it: its distance, its motion from the camera's own
// since the ground stands still, the ground's matte id) or the sky; so the
// ground costs no pass of its own. Distance and motion come from sample 0
// (unfiltered, as Blender's Z and Vector); the Cryptomatte ranks from all
// samples: each matte id's share, highest first (ties: the id met first),
// six ranks as (id, coverage) pairs in three targets. The samples are
// data_sample.glsl's words.
//
// Every loop runs a constant count, so the compiler unrolls it and the
// arrays stay in registers: llvmpipe turns a dynamic index into a gather.
const int kMaxSamples = 8;

noperspective in vec4 v_near_h;  // environment.vert
noperspective in vec4 v_far_h;
uniform usampler2DMS u_data;
uniform int u_samples;
uniform bool u_ground;  // false: a transparent render, no ground
uniform float u_ground_y_m;
uniform float u_half_extent_m;
uniform vec3 u_camera_m;
uniform mat4 u_world_to_clip;
uniform mat4 u_previous_world_to_clip;
uniform mat4 u_next_world_to_clip;
uniform vec2 u_viewport_px;
uniform float u_ground_matte_id;

layout(location = 0) out vec4 o_depth_motion;
layout(location = 1) out vec4 o_ranks01;
layout(location = 2) out vec4 o_ranks23;
layout(location = 3) out vec4 o_ranks45;
layout(location = 4) out vec4 o_previous_motion;

// A sample as (distance m, motion to next px, motion from previous px, id).
struct Data {
  float distance_m;
  vec2 to_next_px, from_previous_px;
  float id;
};

Data unpacked(uvec4 w) {
  return Data(uintBitsToFloat(w.x), unpackHalf2x16(w.y), unpackHalf2x16(w.z), uintBitsToFloat(w.w));
}

Data ground_or_sky() {
  const Data sky = Data(1e10, vec2(0.0), vec2(0.0), 0.0);  // Blender's Z for the background
  if (!u_ground) return sky;
  vec3 near_m = v_near_h.xyz / v_near_h.w;
  vec3 dir = v_far_h.xyz / v_far_h.w - near_m;
  float s = (u_ground_y_m - near_m.y) / dir.y;
  vec3 p = near_m + s * dir;
  bool hit = s >= 0.0 && s <= 1.0 &&
             all(lessThanEqual(abs(p.xz - u_camera_m.xz), vec2(u_half_extent_m)));
  if (!hit) return sky;
  vec4 now = u_world_to_clip * vec4(p, 1.0);
  return Data(distance(p, u_camera_m),
              motion_px(now, u_next_world_to_clip * vec4(p, 1.0), u_viewport_px),
              motion_px(u_previous_world_to_clip * vec4(p, 1.0), now, u_viewport_px),
              u_ground_matte_id);
}

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  Data ground = ground_or_sky();
  Data first = unpacked(texelFetch(u_data, px, 0));
  if (first.id == 0.0) first = ground;  // 0: nothing there
  o_depth_motion = vec4(first.distance_m, first.to_next_px, 0.0);
  o_previous_motion = vec4(first.from_previous_px, 0.0, 0.0);

  float ids[kMaxSamples];
  for (int i = 0; i < kMaxSamples; ++i) {
    float id = i < u_samples ? uintBitsToFloat(texelFetch(u_data, px, i).w) : 0.0;
    ids[i] = id == 0.0 && i < u_samples ? ground.id : id;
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
