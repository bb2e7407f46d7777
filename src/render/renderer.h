#pragma once
// Draws a scene::FrameDrawList into a Image with GL (DESIGN.md
// "Rendering"): sun + shadow map onto the ground, sky gradient, checker
// ground, lit textured double-sided alpha-cut materials, optional trail, MSAA,
// sRGB-correct output, optional straight alpha. Always into our own FBOs.
//
// Same inputs give the same bytes on every call and in every process.

#include <memory>

#include "base/image.h"
#include "base/linear_image.h"
#include "render/gl/gl_context.h"
#include "render/passes/data_pass_io.h"
#include "scene/draw_list.h"
#include "scene/model.h"

namespace papilio::render {

struct RenderSettings {
  int width = 1280;  // px
  int height = 720;  // px
  int msaa = 4;      // samples per pixel; 0 or 1 = no multisampling
  // Half-float targets for render_linear() (EXR); render() then is not allowed.
  bool linear_output = false;
  // render_data() will be called at this many samples a pixel (1 without
  // mattes, msaa with them; 0: never): its targets count in the start-up
  // checks (render/frame/gl_memory.h), so a size too large fails there, not mid-run.
  int data_pass_samples = 0;
  // Frames will show a crowd (FrameDrawList::far_stand_ins): make the meshes'
  // far stand-ins at start-up (render/model/instances.h). Off, none is made.
  bool far_stand_ins = false;
  // Only the model's first this many meshes get one (the cast's; a set's,
  // after them, is never small on screen); -1: all of them.
  int far_stand_in_meshes = -1;
};

class Renderer {
 public:
  // `context` must outlive the renderer. Uploads the model's meshes and
  // textures once. Throws InputError for a bad size, msaa or model (naming
  // the value and the allowed range), std::runtime_error for GL failures.
  Renderer(GlContext& context, const scene::Model& model, RenderSettings settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const scene::FrameDrawList& frame);
  // Same, reusing `out`'s storage (no allocation once it has the right size).
  void render(const scene::FrameDrawList& frame, Image& out);

  // Linear light, premultiplied RGBA (render.tone_curve applies as in
  // render(); the EXR path turns it off), rows top to bottom.
  void render_linear(const scene::FrameDrawList& frame, LinearImage& out);
  // Distance, motion and mattes of the frame's meshes, ground and plants
  // (not its trail). std::invalid_argument when `input`'s sizes do not
  // match the frame's items.
  void render_data(const scene::FrameDrawList& frame, const DataPassInput& input, DataPasses& out);

  const RenderSettings& settings() const { return settings_; }
  int samples() const;  // actual MSAA samples the driver gave, 0 = none

 private:
  struct Impl;
  void draw(const scene::FrameDrawList& frame);
  GlContext& context_;
  RenderSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace papilio::render
