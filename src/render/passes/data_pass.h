#pragma once
// Internal: the EXR data passes. The frame's ground and meshes are drawn into
// a multisampled RGBA32UI target as (camera distance, motion to the next
// frame and from the previous one in pixels, matte id: data_sample.glsl),
// then resolved into five single-sample float targets,
// the ground filling the samples nothing covered: distance and motion from
// sample 0, Cryptomatte ranks from all samples (data_resolve.frag). The meadow's plants are in them
// (as ground); the trail, a guide drawn over the picture, is not.

#include "render/frame/frame_constants.h"
#include "render/gl/gl_object.h"
#include "render/gl/shader_program.h"
#include "render/model/gpu_model.h"
#include "render/passes/data_pass_io.h"
#include "render/passes/plant_pass.h"
#include "scene/draw_list.h"

namespace papilio::render::detail {

class DataPass {
 public:
  DataPass(int width_px, int height_px, int msaa);

  void draw(const GpuModel& model, const scene::FrameDrawList& frame,
            const FrameConstants& constants, const DataPassInput& input, PlantPass& plants) const;
  // Reads the resolved targets (bound by draw()) into `out`.
  void read(const DataPassInput& input, DataPasses& out) const;

 private:
  int width_px_, height_px_, samples_;
  ShaderProgram mesh_, resolve_;
  struct MeshUniforms {
    GLint world_to_clip, previous_world_to_clip, next_world_to_clip, camera, viewport,
        model_to_world, previous_model_to_world, next_model_to_world, matte_id, base_alpha,
        use_texture, alpha_cutoff;
  } mesh_uniforms_;
  struct ResolveUniforms {
    GLint clip_to_world, ground, ground_y, half_extent, camera, world_to_clip,
        previous_world_to_clip, next_world_to_clip, viewport, ground_matte_id;
  } resolve_uniforms_;
  GlObject samples_fbo_, samples_texture_, samples_depth_;
  GlObject resolved_fbo_;
  // Distance and motion to next, ranks 0-1, 2-3, 4-5, motion from previous.
  static constexpr int kResolvedTargets = 5;
  GlObject resolved_[kResolvedTargets];
  GlObject empty_vertex_array_;
};

}  // namespace papilio::render::detail
