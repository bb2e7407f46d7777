// The model layer (premultiplied linear colour, coverage in alpha), blended
// over the environment, or written before it goes beneath; depth 0 marks a
// covered pixel (composite_ms.frag). Single-sample layer.
uniform sampler2D u_layer;

out vec4 o_color;

void main() {
  o_color = texelFetch(u_layer, ivec2(gl_FragCoord.xy), 0);
  gl_FragDepth = o_color.a >= 1.0 ? 0.0 : 1.0;
}
