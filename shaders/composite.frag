// The model layer (premultiplied linear colour, coverage in alpha), blended
// over the environment, or written before it goes beneath, its covered
// pixels marked in depth (composite_ms.frag). Single-sample layer.
uniform sampler2D u_layer;
#if MARK_COVERED
uniform sampler2D u_layer_depth;
#endif

out vec4 o_color;

void main() {
  ivec2 px = ivec2(gl_FragCoord.xy);
  o_color = texelFetch(u_layer, px, 0);
#if MARK_COVERED
  gl_FragDepth = o_color.a >= 1.0 ? 0.5 + 0.5 * texelFetch(u_layer_depth, px, 0).r : 0.0;
#endif
}
