// The multisampled model layer, resolved here: the mean of its samples in
// linear light (the sRGB texture decodes on fetch), then blended "over" the
// environment with (ONE, ONE_MINUS_SRC_ALPHA). Replaces a glBlitFramebuffer
// resolve plus a composite pass, and only runs inside the layer's scissor box.
uniform sampler2DMS u_layer;
uniform int u_samples;

out vec4 o_color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < u_samples; ++i) sum += texelFetch(u_layer, px, i);
  o_color = sum / float(u_samples);
}
