// Alpha-cut casters: the wing outline, not its quad, casts the shadow.
in vec2 v_uv;

uniform float u_base_alpha;
uniform bool u_use_texture;
uniform sampler2D u_albedo;
uniform float u_alpha_cutoff;

void main() {
  float alpha = u_base_alpha;
  if (u_use_texture) alpha *= texture(u_albedo, v_uv).a;
  if (alpha < u_alpha_cutoff) discard;
}
