// Core profile has no wide lines: expand each segment into a screen-space
// quad of u_width_px, after clipping it to the near plane so w stays > 0.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

uniform vec2 u_viewport_px;
uniform float u_width_px;

void main() {
  vec4 a = gl_in[0].gl_Position;
  vec4 b = gl_in[1].gl_Position;
  // Near plane in GL clip space: z + w >= 0.
  float da = a.z + a.w;
  float db = b.z + b.w;
  if (da < 0.0 && db < 0.0) return;
  if (da < 0.0) a = mix(a, b, da / (da - db));
  if (db < 0.0) b = mix(b, a, db / (db - da));

  vec2 a_px = a.xy / a.w * 0.5 * u_viewport_px;
  vec2 b_px = b.xy / b.w * 0.5 * u_viewport_px;
  vec2 along = b_px - a_px;
  float len = length(along);
  vec2 dir = len > 1e-6 ? along / len : vec2(1.0, 0.0);
  vec2 side_ndc = vec2(-dir.y, dir.x) * u_width_px / u_viewport_px;  // half width, in NDC

  gl_Position = vec4(a.xy + side_ndc * a.w, a.zw); EmitVertex();
  gl_Position = vec4(a.xy - side_ndc * a.w, a.zw); EmitVertex();
  gl_Position = vec4(b.xy + side_ndc * b.w, b.zw); EmitVertex();
  gl_Position = vec4(b.xy - side_ndc * b.w, b.zw); EmitVertex();
  EndPrimitive();
}
