// The sky alone, where no pixel's view segment can meet the ground (outside
// FrameBounds::ground): environment.frag's miss, without the ground's
// noise, which llvmpipe would compute under a mask anyway.
out vec4 o_color;

void main() { o_color = vec4(display(background(normalize(view_segment()))), 1.0); }
