// The multisampled model layer, resolved here: the mean of its samples in
// linear light (the sRGB texture decodes on fetch), blended over the
// environment, or written before the environment goes beneath it
// (environment_pass.h). Replaces a glBlitFramebuffer resolve plus a composite
// pass, and only runs inside the layer's scissor box. Depth 0 marks a pixel
// the layer covers in every sample: nothing beneath can show there, so the
// environment is not shaded there.
uniform sampler2DMS u_layer;
uniform int u_samples;

out vec4 o_color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < u_samples; ++i) sum += texelFetch(u_layer, px, i);
  o_color = sum / float(u_samples);
  gl_FragDepth = o_color.a >= 1.0 ? 0.0 : 1.0;
}
