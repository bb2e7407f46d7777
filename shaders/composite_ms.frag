// The multisampled model layer, resolved here: the mean of its samples in
// linear light (the sRGB texture decodes on fetch), blended over the
// environment, or written before the environment goes beneath it
// (environment_pass.h). Replaces a glBlitFramebuffer resolve plus a composite
// pass, and only runs inside the layer's scissor box. MARK_COVERED: a pixel
// the layer covers in every sample gets 0.5 + its farthest sample's depth / 2,
// any other 0, so that what goes beneath skips the first kind and plants in
// front of the layer are drawn there alone (renderer.cpp).
uniform sampler2DMS u_layer;
#if MARK_COVERED
uniform sampler2DMS u_layer_depth;
#endif
uniform int u_samples;

out vec4 o_color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  vec4 sum = vec4(0.0);
  for (int i = 0; i < u_samples; ++i) sum += texelFetch(u_layer, px, i);
  o_color = sum / float(u_samples);
#if MARK_COVERED
  float farthest = 0.0;
  if (o_color.a >= 1.0)
    for (int i = 0; i < u_samples; ++i)
      farthest = max(farthest, texelFetch(u_layer_depth, px, i).r);
  gl_FragDepth = o_color.a >= 1.0 ? 0.5 + 0.5 * farthest : 0.0;
#endif
}
