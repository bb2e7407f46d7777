#include "render/renderer.h"

#include <algorithm>
#include <optional>

#include <glad/gl.h>

#include <stdexcept>

#include "render/frame/float_readback.h"
#include "render/frame/frame_bounds.h"
#include "render/frame/frame_constants.h"
#include "render/frame/readback.h"
#include "render/frame/render_targets.h"
#include "render/gl/gl_check.h"
#include "render/model/gpu_model.h"
#include "render/passes/data_pass.h"
#include "render/passes/environment_pass.h"
#include "render/passes/mesh_pass.h"
#include "render/passes/plant_pass.h"
#include "render/passes/self_shadow.h"
#include "render/passes/shadow_map.h"
#include "render/passes/trail_pass.h"

namespace papilio::render {
namespace {
// 1024^2 covers shadow_radius_m = 3 m at ~6 mm per texel and keeps the depth
// pass cheap on llvmpipe.
constexpr int kShadowMapSizePx = 1024;
// The model's map on itself spans only its bounding sphere (self_shadow.h).
constexpr int kSelfShadowMapSizePx = 512;
}  // namespace

struct Renderer::Impl {
  Impl(const scene::Model& model, const RenderSettings& settings)
      : targets(settings.width, settings.height, settings.msaa, settings.linear_output,
                settings.data_pass_samples),
        gpu_model(model, detail::get_gl_int(GL_MAX_TEXTURE_SIZE), settings.far_stand_ins,
                  settings.far_stand_in_meshes),
        shadow_map(kShadowMapSizePx),
        set_shadow_map(kShadowMapSizePx),
        self_shadow_map(kSelfShadowMapSizePx) {
    detail::check_gl("building the renderer");
  }

  detail::RenderTargets targets;
  detail::GpuModel gpu_model;
  detail::ShadowMap shadow_map;      // the sun's over the ground and the set: every caster
  detail::ShadowMap set_shadow_map;  // the same texels, the set's casters alone
  detail::ShadowMap self_shadow_map;
  detail::PlantPass plants;
  detail::MeshPass meshes;
  detail::EnvironmentPass environment;
  detail::TrailPass trail;
  std::unique_ptr<detail::DataPass> data;  // made on the first render_data()
  int data_samples = 0;
};

Renderer::Renderer(GlContext& context, const scene::Model& model, RenderSettings settings)
    : context_(context), settings_(settings) {
  context_.make_current();
  detail::check_gl("entering the renderer (error left by earlier GL use)");
  impl_ = std::make_unique<Impl>(model, settings_);
}

Renderer::~Renderer() {
  // GL objects are deleted in the context that made them.
  try {
    context_.make_current();
  } catch (...) {
    // Nothing sensible to do in a destructor; the driver frees them with the context.
  }
}

int Renderer::samples() const { return impl_->targets.samples(); }

Image Renderer::render(const scene::FrameDrawList& frame) {
  Image image;
  render(frame, image);
  return image;
}

void Renderer::render(const scene::FrameDrawList& frame, Image& out) {
  if (settings_.linear_output)
    throw std::logic_error("Renderer::render: made for linear output; call render_linear");
  draw(frame);
  Impl& r = *impl_;
  r.targets.bind_output_for_reading();
  out.width = settings_.width;
  out.height = settings_.height;
  out.rgba.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 4u);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, out.width, out.height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  detail::check_gl("reading back the frame");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  detail::flip_rows_in_place(out);
  if (frame.environment.transparent) detail::unpremultiply_srgb_in_place(out);
}

void Renderer::render_linear(const scene::FrameDrawList& frame, LinearImage& out) {
  if (!settings_.linear_output)
    throw std::logic_error("Renderer::render_linear: made for 8-bit output; call render");
  draw(frame);
  impl_->targets.bind_output_for_reading();
  detail::read_float_pixels(settings_.width, settings_.height, out);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::render_data(const scene::FrameDrawList& frame, const DataPassInput& input,
                           DataPasses& out) {
  if (input.next_model_to_world.size() != frame.items.size() ||
      input.previous_model_to_world.size() != frame.items.size() ||
      input.item_matte_id.size() != frame.items.size())
    throw std::invalid_argument(
        "Renderer::render_data: one previous and one next transform and an id per item");
  context_.make_current();
  Impl& r = *impl_;
  const detail::FrameConstants constants =
      detail::prepare_frame(frame, r.gpu_model.mesh_count(), kShadowMapSizePx);
  // Mattes need every MSAA sample; distance and motion are one sample a pixel,
  // and drawing them multisampled would cost 4x the fill for nothing.
  const int samples = input.mattes ? settings_.msaa : 1;
  if (!r.data || r.data_samples != samples) {
    r.data = std::make_unique<detail::DataPass>(settings_.width, settings_.height, samples);
    r.data_samples = samples;
  }
  r.data->draw(r.gpu_model, frame, constants, input, r.plants);
  r.data->read(input, out);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(0);
  glUseProgram(0);
  detail::check_gl("the data passes");
}

void Renderer::draw(const scene::FrameDrawList& frame) {
  context_.make_current();
  Impl& r = *impl_;
  const int width = settings_.width;
  const int height = settings_.height;
  const detail::FrameConstants constants =
      detail::prepare_frame(frame, r.gpu_model.mesh_count(), kShadowMapSizePx);
  // Boxes outside which a pass changes nothing (frame_bounds.h): llvmpipe
  // pays per pixel touched, and the butterfly covers a few % of the frame.
  // The set's boxes count for the layer and the sun's map, not for the
  // butterfly's map on itself.
  std::vector<detail::PlacedBox> drawn, cast;
  drawn.reserve(frame.items.size());
  for (const scene::DrawItem& item : frame.items) {
    const detail::GpuMesh& mesh = r.gpu_model.mesh(item.mesh);
    if (mesh.index_count == 0) continue;
    drawn.push_back({mesh.bounds_min_m, mesh.bounds_max_m, item.model_to_world});
    if (item.part != scene::ModelPart::set) cast.push_back(drawn.back());
  }
  const detail::FrameBounds bounds =
      detail::frame_bounds(drawn, frame, constants, width, height, kShadowMapSizePx);
  const bool transparent = frame.environment.transparent;

  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);

  std::optional<detail::SetShadowMaps> set_shadow;
  if (constants.sun_map() && bounds.shadow) {
    glDisable(GL_FRAMEBUFFER_SRGB);
    const detail::PixelBox& c = bounds.shadow_clear;
    r.shadow_map.begin(c.x0, c.y0, c.width(), c.height());
    if (constants.set_shadows) {
      // The set first, offset by its slope as the self map is (it shadows
      // itself), kept apart for the butterflies; then the cast over it.
      r.meshes.draw_shadow_casters(r.gpu_model, frame, constants.world_to_light_clip,
                                   kShadowMapSizePx, true, detail::ItemFilter::set);
      r.shadow_map.copy_to(r.set_shadow_map, c.x0, c.y0, c.width(), c.height());
      r.meshes.draw_shadow_casters(r.gpu_model, frame, constants.world_to_light_clip,
                                   kShadowMapSizePx, false, detail::ItemFilter::cast);
      set_shadow = detail::SetShadowMaps{constants.world_to_shadow_uv,
                                         r.shadow_map.depth_texture(),
                                         r.set_shadow_map.depth_texture(),
                                         kShadowMapSizePx,
                                         2.0f * frame.shadow_radius_m / kShadowMapSizePx,
                                         bounds.shadow_region_uv};
    } else {
      r.meshes.draw_shadow_casters(r.gpu_model, frame, constants.world_to_light_clip,
                                   kShadowMapSizePx, false);
    }
    glDisable(GL_SCISSOR_TEST);
    detail::check_gl("the shadow pass");
  }
  // The model's shadow on itself: wanted with or without a ground. Not for a
  // crowd: one map over a whole flock would give each wing a texel or two;
  // nor when no butterfly is in view (a set's frame may show it alone).
  std::optional<detail::SelfShadowMap> self_shadow;
  const bool cast_in_view = std::any_of(cast.begin(), cast.end(), [&](const auto& box) {
    return detail::box_may_show(box, constants.world_to_clip, width, height, 1.0f);
  });
  if (frame.environment.shadows && !frame.far_stand_ins && !bounds.layer.empty() && cast_in_view) {
    if (const auto view = detail::fit_self_shadow(cast, constants.sun_dir, kSelfShadowMapSizePx)) {
      glDisable(GL_FRAMEBUFFER_SRGB);
      r.self_shadow_map.begin(0, 0, kSelfShadowMapSizePx, kSelfShadowMapSizePx);
      r.meshes.draw_shadow_casters(r.gpu_model, frame, view->world_to_light_clip,
                                   kSelfShadowMapSizePx, true, detail::ItemFilter::cast);
      glDisable(GL_SCISSOR_TEST);
      detail::check_gl("the self-shadow pass");
      self_shadow =
          detail::SelfShadowMap{*view, r.self_shadow_map.depth_texture(), kSelfShadowMapSizePx};
    }
  }

  // Shading is linear; the sRGB targets encode on write and blend in linear.
  glEnable(GL_FRAMEBUFFER_SRGB);
  // Model layer: meshes and trail, multisampled, over alpha 0 (premultiplied),
  // cleared, drawn and later composited only inside bounds.layer. Mesa clears
  // a scissored box by drawing a quad into every sample, and the whole target
  // by filling it, so a box of more than half the target is cleared whole
  // (a 200-butterfly flock's: 6.5 against 8.1 ms a frame).
  const detail::PixelBox& layer = bounds.layer;
  if (!layer.empty()) {
    r.targets.bind_layer_for_drawing();
    glScissor(layer.x0, layer.y0, layer.width(), layer.height());
    if (2.0 * layer.width() * layer.height() <= 1.0 * width * height) glEnable(GL_SCISSOR_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    r.meshes.draw_lit(r.gpu_model, frame, constants, self_shadow ? &*self_shadow : nullptr,
                      set_shadow ? &*set_shadow : nullptr, height);
    r.trail.draw(frame, constants, width, height);
    glDisable(GL_SCISSOR_TEST);
    detail::check_gl("the model layer");
  }

  // The environment at one sample per pixel, and the layer over it: the
  // ground therefore never hides the model (the butterfly flies above it).
  // With a set, whose layer covers much of the frame (every sample of more
  // than half the garden's), the order turns: the layer first, then the
  // plants and the environment beneath it, skipping the pixels it covers.
  // Chosen by the clip (a set's frames all hold its items), not frame by
  // frame; a frame without a set keeps the plain order, as blending the
  // whole environment would cost it more than it saves.
  const bool beneath = !transparent && constants.has_set;
  const bool plants = !transparent && frame.environment.style == scene::EnvironmentStyle::meadow;
  const detail::ShadowMap* ground_shadow = constants.shadows ? &r.shadow_map : nullptr;
  r.targets.bind_output_for_drawing();
  if (transparent || beneath) {
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearDepth(0.0);  // uncovered, as the composite marks it (environment_pass.h)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    r.environment.composite_layer(r.targets.layer_texture(), r.targets.layer_depth_texture(),
                                  r.targets.samples(), layer, true);
    if (plants) r.plants.draw(frame, constants, {width, height}, detail::PlantTarget::beneath);
    if (beneath) r.environment.draw_background(frame, constants, bounds, ground_shadow, true);
    // A plant in front of the set (or a butterfly), over what covers it.
    if (plants) r.plants.draw(frame, constants, {width, height}, detail::PlantTarget::in_front);
  } else {
    r.environment.draw_background(frame, constants, bounds, ground_shadow, false);
    if (plants) r.plants.draw(frame, constants, {width, height}, detail::PlantTarget::over);
    r.environment.composite_layer(r.targets.layer_texture(), r.targets.layer_depth_texture(),
                                  r.targets.samples(), layer, false);
  }
  detail::check_gl("the environment and composite passes");
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace papilio::render
