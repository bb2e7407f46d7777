// One triangle covering the viewport, carrying each corner's points on the
// near and far planes (homogeneous world coordinates). Both are linear in
// window coordinates, so noperspective interpolation gives every pixel its
// exact view segment: cheaper on llvmpipe than a matrix product per pixel.
// The ground-shadow pass uses the same triangle, so it sees the same values.
uniform mat4 u_clip_to_world;

noperspective out vec4 v_near_h;
noperspective out vec4 v_far_h;

void main() {
  vec2 ndc = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  v_near_h = u_clip_to_world * vec4(ndc, -1.0, 1.0);
  v_far_h = u_clip_to_world * vec4(ndc, 1.0, 1.0);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
