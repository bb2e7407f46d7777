// Full-screen triangle at the far plane (depth 1), drawn last with GL_LEQUAL
// so only pixels nothing else covered pay for the sky.
out vec2 v_ndc;

void main() {
  v_ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  gl_Position = vec4(v_ndc, 1.0, 1.0);
}
