// One triangle covering the viewport (no vertex buffer), for the composite,
// which reads the layer at gl_FragCoord; a scissor box limits it to the
// pixels it can change.
void main() {
  vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(ndc, 0.0, 1.0);
}
