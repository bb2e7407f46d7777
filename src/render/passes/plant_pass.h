#pragma once
// Internal: the meadow's grass tufts and flowers (scene/meadow_plants.h), one
// instanced draw over the ground, under the model layer (they stand on the
// ground, below the butterfly): drawn over the ground before the layer's
// composite, or, with a set, twice after it (renderer.cpp): beneath the
// layer where it does not cover every sample, then over it where it does and
// the plant stands in front of it.

#include <cstddef>

#include "render/frame/frame_constants.h"
#include "render/gl/gl_object.h"
#include "render/gl/shader_program.h"

namespace papilio::render::detail {

// How the plants go into the output: back to front over the opaque ground
// (`over`); front to back beneath what it holds (premultiplied, "under"),
// not where the composite marked it covered (`beneath`); or back to front
// over the layer, only where it marked it covered and only in front of its
// farthest sample (`in_front`). The mark (environment_pass.h) is 0 or
// 0.5 + depth / 2; so `beneath` draws at depths in [0.25, 0.5] that pass
// GL_GREATER over 0 alone, and `in_front` at 0.5 + depth / 2, GL_LESS. A
// pixel the layer covers only in part (a silhouette's edge) is marked 0: a
// plant in front of it goes beneath there, so the edge shows across it.
enum class PlantTarget { over, beneath, in_front };

class PlantPass {
 public:
  PlantPass();
  void draw(const scene::FrameDrawList& frame, const FrameConstants& constants,
            glm::ivec2 viewport_px, PlantTarget target);
  // Into the bound data target (data_pass.h): distance, motion, matte id.
  void draw_data(const scene::FrameDrawList& frame, const FrameConstants& constants,
                 glm::ivec2 viewport_px, const glm::mat4& previous_world_to_clip,
                 const glm::mat4& next_world_to_clip, float matte_id);

 private:
  // The plants round this frame's camera that may show in the view into the
  // instance buffer, farthest first or (`front_to_back`) last; their count.
  GLsizei upload_instances(const scene::FrameDrawList& frame, const FrameConstants& constants,
                           glm::ivec2 viewport_px, bool front_to_back);

  ShaderProgram program_;
  ShaderProgram data_;
  LightingUniforms lighting_;
  GLint world_to_clip_, ground_y_, camera_, viewport_;
  struct DataUniforms {
    GLint world_to_clip, previous_world_to_clip, next_world_to_clip, ground_y, camera, viewport,
        matte_id;
  } data_uniforms_;
  GlObject vertex_array_, model_, instances_;
  GLsizei model_vertices_ = 0;  // a plant's, forwards; then again backwards
  std::size_t capacity_bytes_ = 0;
};

}  // namespace papilio::render::detail
