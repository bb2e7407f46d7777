// Resolves the multisampled data target: distance and motion from sample 0
// (unfiltered, as Blender's Z and Vector), and the Cryptomatte ranks from
// all samples: each matte id's share of the samples, highest first (ties:
// the id met first), six ranks as (id, coverage) pairs in three targets.
uniform sampler2DMS u_data;
uniform int u_samples;

layout(location = 0) out vec4 o_depth_motion;
layout(location = 1) out vec4 o_ranks01;
layout(location = 2) out vec4 o_ranks23;
layout(location = 3) out vec4 o_ranks45;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 first = texelFetch(u_data, px, 0);
  o_depth_motion = vec4(first.xyz, 0.0);
  float ids[8];
  float counts[8];
  int n = 0;
  for (int i = 0; i < u_samples; ++i) {
    float id = texelFetch(u_data, px, i).w;
    if (id == 0.0) continue;  // nothing there
    bool found = false;
    for (int j = 0; j < n; ++j) {
      if (ids[j] == id) {
        counts[j] += 1.0;
        found = true;
        break;
      }
    }
    if (!found && n < 8) {
      ids[n] = id;
      counts[n] = 1.0;
      ++n;
    }
  }
  // Insertion sort, highest count first: stable, so ties keep the order met.
  for (int a = 1; a < n; ++a)
    for (int b = a; b > 0 && counts[b] > counts[b - 1]; --b) {
      float t = counts[b]; counts[b] = counts[b - 1]; counts[b - 1] = t;
      t = ids[b]; ids[b] = ids[b - 1]; ids[b - 1] = t;
    }
  float r[12];
  for (int k = 0; k < 6; ++k) {
    r[2 * k] = k < n ? ids[k] : 0.0;
    r[2 * k + 1] = k < n ? counts[k] / float(u_samples) : 0.0;
  }
  o_ranks01 = vec4(r[0], r[1], r[2], r[3]);
  o_ranks23 = vec4(r[4], r[5], r[6], r[7]);
  o_ranks45 = vec4(r[8], r[9], r[10], r[11]);
}
