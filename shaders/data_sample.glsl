// One sample of the EXR data passes' multisampled target (data_pass.h), as
// four 32-bit words: the camera distance's float bits, the motion to the
// next frame and the motion from the previous one as half pairs (in pixels;
// the file stores them as half anyway), and the matte id's float bits (0:
// nothing there). Integer words pass through the target untouched.
#extension GL_ARB_shading_language_packing : require

uvec4 data_sample(float distance_m, vec2 to_next_px, vec2 from_previous_px, float matte_id) {
  return uvec4(floatBitsToUint(distance_m), packHalf2x16(to_next_px),
               packHalf2x16(from_previous_px), floatBitsToUint(matte_id));
}

// Pixels the point moves between two clip positions (NDC y up: pixels up).
vec2 motion_px(vec4 clip_from, vec4 clip_to, vec2 viewport_px) {
  return (clip_to.xy / clip_to.w - clip_from.xy / clip_from.w) * 0.5 * viewport_px;
}
