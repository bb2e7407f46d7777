// Lit, textured, alpha-cut, optionally double-sided material.
in vec3 v_normal;
in vec2 v_uv;

uniform vec4 u_base_color;     // linear RGB + alpha
uniform bool u_use_texture;
uniform sampler2D u_albedo;    // GL_SRGB8_ALPHA8: sampling returns linear
uniform float u_alpha_cutoff;

out vec4 o_color;

void main() {
  vec4 color = u_base_color;
  if (u_use_texture) color *= texture(u_albedo, v_uv);
  if (color.a < u_alpha_cutoff) discard;
  float len = length(v_normal);
  vec3 n = len > 1e-8 ? v_normal / len : vec3(0.0, 1.0, 0.0);
  // A double-sided surface seen from behind is lit as its back face.
  if (!gl_FrontFacing) n = -n;
  // Alpha-cut surfaces are opaque where kept: alpha 1 keeps straight-alpha output exact.
  o_color = vec4(display(shade(color.rgb, n, 1.0)), 1.0);
}
