#pragma once
// Draws a scene::FrameDrawList into a Image with GL (DESIGN.md
// "Rendering"): sun + shadow map onto the ground, sky gradient, checker
// ground, lit textured double-sided alpha-cut materials, optional trail, MSAA,
// sRGB-correct output, optional straight alpha. Always into our own FBOs.
//
// Same inputs give the same bytes on every call and in every process.

#include <memory>

#include "base/image.h"
#include "render/gl_context.h"
#include "scene/draw_list.h"
#include "scene/model.h"

namespace papilio::render {

struct RenderSettings {
  int width = 1280;  // px
  int height = 720;  // px
  int msaa = 4;      // samples per pixel; 0 or 1 = no multisampling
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

  const RenderSettings& settings() const { return settings_; }
  int samples() const;  // actual MSAA samples the driver gave, 0 = none

 private:
  struct Impl;
  GlContext& context_;
  RenderSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace papilio::render
