#pragma once
// Internal: the flight-path trail, a polyline widened to width_px in a
// geometry shader (core profile has no wide lines), alpha blended.

#include "render/frame/frame_constants.h"
#include "render/gl/shader_program.h"

namespace papilio::render::detail {

class TrailPass {
 public:
  TrailPass();

  void draw(const scene::FrameDrawList& frame, const FrameConstants& constants,
            int viewport_width_px, int viewport_height_px);

 private:
  ShaderProgram program_;
  GLint world_to_clip_, viewport_, width_, color_;
  GlObject vertex_array_;
  GlObject points_;
  std::size_t capacity_bytes_ = 0;  // upload_dynamic's: the store grows only
};

}  // namespace papilio::render::detail
