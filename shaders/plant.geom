// The output FBO has one sample a pixel, so the plants antialias their own
// outlines: each triangle grows by u_grow_px in screen space and hands every
// fragment its signed distance in pixels to each original edge. Distance to
// a line is affine in screen space, so noperspective interpolation is exact.
// plant.frag turns the nearest edge's distance into coverage.
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in vec3 g_albedo[];
in vec3 g_world_m[];
in vec3 g_corner[];  // a component over 1.5: the edge opposite that corner is inner

uniform vec2 u_viewport_px;
uniform float u_grow_px;

out vec3 v_albedo;
out vec3 v_world_m;
noperspective out vec3 v_edge_px;

const float kFar = 1e4;  // "no edge here", in pixels

void emit(int i, vec4 clip, vec3 edge_px) {
  v_albedo = g_albedo[i];
  v_world_m = g_world_m[i];
  v_edge_px = edge_px;
  gl_Position = clip;
  EmitVertex();
}

void main() {
  vec4 c[3] = vec4[3](gl_in[0].gl_Position, gl_in[1].gl_Position, gl_in[2].gl_Position);
  if (c[0] == c[1] && c[1] == c[2]) return;  // the other kind's shape, collapsed
  // Crossing the eye plane: GL clips it; drawn whole, without the fade.
  if (min(min(c[0].w, c[1].w), c[2].w) < 1e-3) {
    for (int i = 0; i < 3; ++i) emit(i, c[i], vec3(kFar));
    EndPrimitive();
    return;
  }
  vec2 s[3];
  for (int i = 0; i < 3; ++i) s[i] = (c[i].xy / c[i].w * 0.5 + 0.5) * u_viewport_px;
  // n[i]: unit normal of the edge opposite corner i, pointing inside.
  vec2 n[3];
  float grow[3];
  bool inner[3] = bool[3](g_corner[0].x > 1.5, g_corner[0].y > 1.5, g_corner[0].z > 1.5);
  for (int i = 0; i < 3; ++i) {
    vec2 a = s[(i + 1) % 3], b = s[(i + 2) % 3];
    vec2 along = b - a;
    if (dot(along, along) < 1e-12) return;  // a point or a sliver: covers nothing
    vec2 normal = normalize(vec2(-along.y, along.x));
    n[i] = dot(s[i] - a, normal) < 0.0 ? -normal : normal;
    grow[i] = inner[i] ? 0.0 : u_grow_px;
  }
  for (int i = 0; i < 3; ++i) {
    // Corner i lies on edges j and k: move it so both lines step out by their grow.
    int j = (i + 1) % 3, k = (i + 2) % 3;
    float det = n[j].x * n[k].y - n[j].y * n[k].x;
    vec2 offset = abs(det) > 1e-4
                      ? vec2(-grow[j] * n[k].y + grow[k] * n[j].y,
                             grow[j] * n[k].x - grow[k] * n[j].x) / det
                      : vec2(0.0);
    // A needle-sharp tip would move far; its extra fragments are faded out anyway.
    float len = length(offset);
    if (len > 8.0 * u_grow_px) offset *= 8.0 * u_grow_px / len;
    vec2 p = s[i] + offset;
    vec3 edge_px;
    for (int e = 0; e < 3; ++e)
      edge_px[e] = inner[e] ? kFar : dot(p - s[(e + 1) % 3], n[e]);
    vec2 ndc = p / u_viewport_px * 2.0 - 1.0;
    emit(i, vec4(ndc * c[i].w, c[i].z, c[i].w), edge_px);
  }
  EndPrimitive();
}
