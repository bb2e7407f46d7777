// Every pixel of an opaque frame: ground (unshadowed) or sky. The sun's
// shadow is added by ground_shadow.frag where it can fall.
out vec4 o_color;

void main() {
  vec3 p_m, dir;
  bool hit = ground_hit(p_m, dir);
  vec3 ground = ground_color(p_m, 1.0);
  vec3 sky = background(normalize(dir));
  o_color = vec4(display(hit ? ground : sky), 1.0);
}
