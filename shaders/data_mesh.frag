// A mesh fragment's data sample (data_sample.glsl); alpha-cut as the lit
// pass is, so the mattes match the beauty.
in vec3 v_world_m;
in vec2 v_uv;
in vec4 v_clip_now;
in vec4 v_clip_previous;
in vec4 v_clip_next;

uniform vec3 u_camera_m;
uniform vec2 u_viewport_px;
uniform float u_matte_id;
uniform float u_base_alpha;
uniform bool u_use_texture;
uniform sampler2D u_albedo;
uniform float u_alpha_cutoff;

out uvec4 o_data;

void main() {
  float alpha = u_base_alpha;
  if (u_use_texture) alpha *= texture(u_albedo, v_uv).a;
  if (alpha < u_alpha_cutoff) discard;
  o_data = data_sample(distance(v_world_m, u_camera_m),
                       motion_px(v_clip_now, v_clip_next, u_viewport_px),
                       motion_px(v_clip_previous, v_clip_now, u_viewport_px), u_matte_id);
}
