// The model layer (premultiplied linear colour, coverage in alpha), blended
// "over" the environment with (ONE, ONE_MINUS_SRC_ALPHA). Single-sample layer.
uniform sampler2D u_layer;

out vec4 o_color;

void main() { o_color = texelFetch(u_layer, ivec2(gl_FragCoord.xy), 0); }
