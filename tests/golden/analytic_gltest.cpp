// Analytic image tests on the real asset (assets/butterfly.glb, loaded through
// assimp like a user's model): the answers come from the mesh, its alpha
// texture and the camera matrices, not from a stored image.
//
//   BodyCentreGLTest        the body node's origin, projected through the frame's
//                           own camera (follow, side, fixed), lands on the body's
//                           pixels, and the thorax's silhouette centroid is where
//                           the projected mesh puts it.
//   WingSilhouetteGLTest    wings at θ = 0 seen straight from above (orthographic)
//                           cover the area the mesh and its alpha texture predict.
//   WingStrokeGLTest        seen from the side, at θ = +60° the wing pixels sit
//                           above the body centre and at θ = -60° below it, by the
//                           projected amount.
//
// The prediction (predict_silhouette) splits every triangle into small
// sub-triangles, keeps those whose texture alpha at their centre passes the
// material's cutoff (as the shader's discard does), projects them through the
// camera and sums their screen area and area-weighted centre. It is exact up to
// sampling when the kept pieces do not overlap on screen (one flat wing, or two
// wings side by side; a closed convex body counted through its front faces).
// The measurement is alpha-weighted (MSAA coverage makes alpha fractional at
// the edges), with pixel centres at +0.5.

#include <gtest/gtest.h>

#include "support/alpha_coverage.h"

#include <cmath>
#include <functional>
#include <glm/gtc/matrix_transform.hpp>
#include <iostream>
#include <numbers>

#include "anim/bake.h"
#include "io/model/model_binding.h"
#include "io/model/model_import.h"
#include "io/scene/scene_file.h"
#include "render/renderer.h"
#include "scene/frame_builder.h"
#include "scene/pose_transforms.h"
#include "scene/wing_planform.h"

namespace papilio::golden {
namespace {

const char* const kAsset = PAPILIO_SOURCE_DIR "/assets/butterfly.glb";

struct Asset {
  scene::Model model;
  scene::ModelBinding binding;
};

const Asset& asset() {
  static const Asset a = [] {
    Asset x;
    x.model = io::load_model(kAsset);
    x.binding = io::bind_model_nodes(x.model, "body", "wing_left", "wing_right", kAsset);
    return x;
  }();
  return a;
}

// True for `node` and every node below it.
bool is_in_subtree(const scene::Model& m, int node, int root) {
  for (int n = node; n >= 0; n = m.nodes[static_cast<std::size_t>(n)].parent)
    if (n == root) return true;
  return false;
}

// The same nodes (so the same binding and transforms), meshes only where keep(node).
scene::Model with_meshes_where(const scene::Model& m, const std::function<bool(int)>& keep) {
  scene::Model out = m;
  for (std::size_t n = 0; n < out.nodes.size(); ++n)
    if (!keep(static_cast<int>(n))) out.nodes[n].meshes.clear();
  return out;
}

int count_meshes(const scene::Model& m) {
  int k = 0;
  for (const scene::ModelNode& n : m.nodes) k += static_cast<int>(n.meshes.size());
  return k;
}

bool is_wing(const Asset& a, int n) {
  return is_in_subtree(a.model, n, a.binding.left_wing) ||
         is_in_subtree(a.model, n, a.binding.right_wing);
}

// --- measurement ---------------------------------------------------------------

using Silhouette = testing::AlphaCoverage;

Silhouette measure(const papilio::Image& image) { return testing::alpha_coverage(image); }

int alpha_at_pixel(const papilio::Image& image, double x_px, double y_px) {
  const int x = static_cast<int>(std::floor(x_px));
  const int y = static_cast<int>(std::floor(y_px));
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return -1;
  return image.rgba[(std::size_t(y) * image.width + x) * 4 + 3];
}

// --- prediction ----------------------------------------------------------------

struct ScreenPoint {
  glm::dvec2 ndc{0.0};
};

ScreenPoint project(const glm::dmat4& view_projection, const glm::dvec3& world) {
  const glm::dvec4 clip = view_projection * glm::dvec4(world, 1.0);
  return {glm::dvec2(clip) / clip.w};
}

glm::dvec2 to_pixels(glm::dvec2 ndc, int width, int height) {
  return {(ndc.x * 0.5 + 0.5) * width, (0.5 - ndc.y * 0.5) * height};
}

glm::dvec2 project_px(const scene::CameraView& camera, const glm::dvec3& world, int width,
                      int height) {
  const glm::dmat4 vp = glm::dmat4(camera.projection) * glm::dmat4(camera.view);
  return to_pixels(project(vp, world).ndc, width, height);
}

// Texture alpha as the GPU samples the base level: bilinear, repeat, texel centres at +0.5.
double texture_alpha(const papilio::Image& t, glm::dvec2 uv) {
  const double x = uv.x * t.width - 0.5;
  const double y = uv.y * t.height - 0.5;
  const int x0 = static_cast<int>(std::floor(x));
  const int y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  auto at = [&t](int i, int j) {
    i = ((i % t.width) + t.width) % t.width;
    j = ((j % t.height) + t.height) % t.height;
    return t.rgba[(std::size_t(j) * t.width + i) * 4 + 3] / 255.0;
  };
  const double top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx;
  const double bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
  return top * (1 - fy) + bottom * fy;
}

// Screen area and centroid of the model's kept surface (see the file comment).
// Double-sided materials count both faces; others only their front faces
// (counter-clockwise on screen, GL's default), which for a closed convex mesh
// tile its silhouette exactly once.
Silhouette predict_silhouette(const scene::Model& model, const std::vector<glm::mat4>& world,
                              const scene::CameraView& camera, int width, int height,
                              int subdivisions = 16) {
  const glm::dmat4 vp = glm::dmat4(camera.projection) * glm::dmat4(camera.view);
  const double px_per_ndc2 = 0.25 * width * height;
  double area = 0, sx = 0, sy = 0;
  const int n = subdivisions;
  for (std::size_t node = 0; node < model.nodes.size(); ++node) {
    const glm::dmat4 to_world(world[node]);
    for (int mesh_index : model.nodes[node].meshes) {
      const scene::Mesh& mesh = model.meshes[static_cast<std::size_t>(mesh_index)];
      const scene::Material& material = model.materials[static_cast<std::size_t>(mesh.material)];
      const papilio::Image* texture =
          material.texture >= 0 ? &model.textures[static_cast<std::size_t>(material.texture)]
                                : nullptr;
      for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        glm::dvec2 p[3];
        glm::dvec2 uv[3];
        for (int k = 0; k < 3; ++k) {
          const scene::Vertex& v = mesh.vertices[mesh.indices[i + static_cast<std::size_t>(k)]];
          p[k] = project(vp, glm::dvec3(to_world * glm::dvec4(glm::dvec3(v.position), 1.0))).ndc;
          uv[k] = glm::dvec2(v.uv);
        }
        // Barycentric grid point (a, b) = p0 + a/n (p1 - p0) + b/n (p2 - p0). The
        // projection of one small flat triangle is affine to well below a pixel.
        auto grid = [&](const glm::dvec2* q, double a, double b) {
          return q[0] + (a / n) * (q[1] - q[0]) + (b / n) * (q[2] - q[0]);
        };
        auto add = [&](double a0, double b0, double a1, double b1, double a2, double b2) {
          const glm::dvec2 s0 = grid(p, a0, b0), s1 = grid(p, a1, b1), s2 = grid(p, a2, b2);
          double signed_area =
              0.5 * ((s1.x - s0.x) * (s2.y - s0.y) - (s2.x - s0.x) * (s1.y - s0.y));
          if (material.double_sided) signed_area = std::abs(signed_area);
          if (signed_area <= 0) return;
          if (material.alpha_cutoff > 0) {
            const glm::dvec2 uvc = grid(uv, (a0 + a1 + a2) / 3, (b0 + b1 + b2) / 3);
            const double alpha =
                material.base_color.a * (texture ? texture_alpha(*texture, uvc) : 1.0);
            if (alpha < material.alpha_cutoff) return;
          }
          const glm::dvec2 c = to_pixels((s0 + s1 + s2) / 3.0, width, height);
          const double a_px = signed_area * px_per_ndc2;
          area += a_px;
          sx += a_px * c.x;
          sy += a_px * c.y;
        };
        for (int a = 0; a < n; ++a) {
          for (int b = 0; a + b < n; ++b) {
            add(a, b, a + 1, b, a, b + 1);
            if (a + b + 2 <= n) add(a + 1, b, a + 1, b + 1, a, b + 1);
          }
        }
      }
    }
  }
  Silhouette s;
  s.area_px = area;
  if (area > 0) {
    s.x_px = sx / area;
    s.y_px = sy / area;
  }
  return s;
}

std::string describe(const char* what, const Silhouette& s) {
  return std::string(what) + ": area " + std::to_string(s.area_px) + " px, centroid (" +
         std::to_string(s.x_px) + ", " + std::to_string(s.y_px) + ")";
}

// Frame settings exactly as render_clip makes them, but transparent and without a trail.
scene::FrameSettings transparent_settings(const io::SceneConfig& sc, int width, int height) {
  scene::FrameSettings f = sc.frame;
  f.environment.transparent = true;
  f.trail = false;
  f.aspect_ratio = static_cast<double>(width) / height;
  f.stroke_period_s = 1.0 / sc.flight.stroke.frequency_hz;
  return f;
}

// --- (a) the body's projected centre ---------------------------------------------

// Frame 120 (t = 2 s, mid-upstroke) of the default flight, 640x360, wings hidden.
// The fixed camera stands 30 m down the course; at t = 2 s the butterfly is a
// speck from there, so for it the test moves the camera (camera.fixed_position_m,
// as a user could) to 0.5 m beside the body.
//   thorax only (an ellipsoid centred on the body origin): measured centroid
//     within 0.5 px of the projected mesh's, and within 2 px of the projected
//     body origin (perspective shifts a silhouette's centre off the projected
//     centre by far less than that at these distances);
//   whole body without wings: the pixel under the projected origin is covered
//     (alpha >= 128).
void check_body_centre(scene::CameraMode mode) {
  constexpr int kW = 640, kH = 360;
  constexpr std::int64_t kFrame = 120;
  const Asset& a = asset();
  io::SceneConfig sc = io::load_scene(std::nullopt, {});
  sc.frame.camera.mode = mode;
  const physics::FlightModel flight = physics::make_flight_model(sc.flight);
  anim::BakeOptions bake;
  bake.first_frame = bake.last_frame = kFrame;
  const anim::Track track = anim::bake_track(flight, bake);
  const anim::Pose& pose = track.poses.at(0);
  if (mode == scene::CameraMode::fixed)
    sc.frame.camera.fixed_position_m = pose.body_position_m + glm::dvec3(0.45, 0.1, 0.2);
  const scene::FrameSettings settings = transparent_settings(sc, kW, kH);

  const int thorax_node = [&] {
    for (std::size_t n = 0; n < a.model.nodes.size(); ++n)
      if (a.model.nodes[n].name == "thorax") return static_cast<int>(n);
    return -1;
  }();
  ASSERT_GE(thorax_node, 0) << "the asset should have a 'thorax' node";
  const scene::Model thorax = with_meshes_where(a.model, [&](int n) { return n == thorax_node; });
  const scene::Model body = with_meshes_where(a.model, [&](int n) { return !is_wing(a, n); });
  ASSERT_EQ(count_meshes(thorax), 1);
  ASSERT_LT(count_meshes(body), count_meshes(a.model));

  const auto context = render::create_gl_context(render::GlBackend::osmesa);
  const scene::FrameDrawList thorax_frame =
      scene::build_frame(thorax, a.binding, track, pose, pose, settings);
  render::Renderer thorax_renderer(*context, thorax, {kW, kH, 4});
  const Silhouette measured = measure(thorax_renderer.render(thorax_frame));
  const std::vector<glm::mat4> world = scene::node_world_transforms(thorax, a.binding, pose);
  const Silhouette predicted = predict_silhouette(thorax, world, thorax_frame.camera, kW, kH, 4);
  const glm::dvec3 origin(world[static_cast<std::size_t>(a.binding.body)][3]);
  const glm::dvec2 origin_px = project_px(thorax_frame.camera, origin, kW, kH);
  SCOPED_TRACE(describe("measured", measured) + "; " + describe("predicted", predicted) +
               "; body origin projects to (" + std::to_string(origin_px.x) + ", " +
               std::to_string(origin_px.y) + ")");
  std::cout << scene::camera_mode_name(mode) << ": thorax " << describe("measured", measured)
            << "; " << describe("predicted", predicted) << "; body origin at (" << origin_px.x
            << ", " << origin_px.y << ")\n";
  ASSERT_GT(measured.area_px, 10.0) << "thorax not visible";
  EXPECT_NEAR(measured.area_px, predicted.area_px, 0.05 * predicted.area_px + 2.0);
  EXPECT_NEAR(measured.x_px, predicted.x_px, 0.5);
  EXPECT_NEAR(measured.y_px, predicted.y_px, 0.5);
  EXPECT_NEAR(measured.x_px, origin_px.x, 2.0);
  EXPECT_NEAR(measured.y_px, origin_px.y, 2.0);

  render::Renderer body_renderer(*context, body, {kW, kH, 4});
  const papilio::Image body_image =
      body_renderer.render(scene::build_frame(body, a.binding, track, pose, pose, settings));
  EXPECT_GE(alpha_at_pixel(body_image, origin_px.x, origin_px.y), 128)
      << "the projected body origin should land on a body pixel";
}

TEST(BodyCentreGLTest, FollowCameraProjectsBodyOriginOntoBody) {
  check_body_centre(scene::CameraMode::follow);
}
TEST(BodyCentreGLTest, SideCameraProjectsBodyOriginOntoBody) {
  check_body_centre(scene::CameraMode::side);
}
TEST(BodyCentreGLTest, FixedCameraProjectsBodyOriginOntoBody) {
  check_body_centre(scene::CameraMode::fixed);
}

// --- (b) the wings' silhouette from above ------------------------------------------

// A pose at the origin: no pitch, wings at θ.
anim::Pose still_pose(double theta_rad, double pitch_rad = 0.0) {
  anim::Pose p;
  p.wing_theta_rad = theta_rad;
  p.body_pitch_rad = pitch_rad;
  return p;
}

// Wings only, θ = 0, orthographic camera 1 m above looking down -Y (image up =
// +Z, the head). 480x320 px over 0.144 x 0.096 m: 0.3 mm per pixel, so the two
// wings (~0.11 m tip to tip) cover several thousand pixels.
// Tolerance: measured alpha-weighted area within 2 % of the predicted one
// (edge anti-aliasing, mip-level alpha vs the base level, sampling), and the
// centroid within 1 px (both wings together: x near the body axis).
// The wings alone at θ = 0, from 1 m straight above through an orthographic
// camera `half_width_m` either side of the body axis.
struct TopView {
  scene::Model wings;
  anim::Pose pose = still_pose(0.0);
  scene::FrameDrawList frame;
  papilio::Image image;
};

TopView render_top_view(int width_px, int height_px, double half_width_m, int msaa) {
  const Asset& a = asset();
  TopView v;
  v.wings = with_meshes_where(a.model, [&](int n) { return is_wing(a, n); });
  io::SceneConfig sc = io::load_scene(std::nullopt, {});
  const scene::FrameSettings settings = transparent_settings(sc, width_px, height_px);
  anim::Track track;  // no trail
  v.frame = scene::build_frame(v.wings, a.binding, track, v.pose, v.pose, settings);
  v.frame.camera.position_m = {0.0f, 1.0f, 0.0f};
  v.frame.camera.view = glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0), glm::vec3(0, 0, 1));
  const float hw = static_cast<float>(half_width_m);
  const float hh = static_cast<float>(half_width_m * height_px / width_px);
  v.frame.camera.projection = glm::ortho(-hw, hw, -hh, hh, 0.5f, 1.5f);
  const auto context = render::create_gl_context(render::GlBackend::osmesa);
  render::Renderer renderer(*context, v.wings, {width_px, height_px, msaa});
  v.image = renderer.render(v.frame);
  return v;
}

TEST(WingSilhouetteGLTest, TopViewAtZeroThetaCoversPredictedArea) {
  constexpr int kW = 480, kH = 320;
  constexpr double kHalfWidthM = 0.072;
  const Asset& a = asset();
  const TopView view = render_top_view(kW, kH, kHalfWidthM, 4);
  const scene::Model& wings = view.wings;
  ASSERT_EQ(count_meshes(wings), 2);
  const anim::Pose& pose = view.pose;
  const scene::FrameDrawList& frame = view.frame;
  const papilio::Image& image = view.image;
  const Silhouette measured = measure(image);
  const Silhouette predicted = predict_silhouette(
      wings, scene::node_world_transforms(wings, a.binding, pose), frame.camera, kW, kH, 24);
  SCOPED_TRACE(describe("measured", measured) + "; " + describe("predicted", predicted));
  const double m2_per_px = (2 * kHalfWidthM / kW) * (2 * kHalfWidthM / kW);
  std::cout << "wing area from above: measured " << measured.area_px * m2_per_px * 1e4
            << " cm^2, predicted " << predicted.area_px * m2_per_px * 1e4 << " cm^2 ("
            << measured.area_px << " vs " << predicted.area_px << " px)\n";
  ASSERT_GT(predicted.area_px, 2000.0);
  EXPECT_NEAR(measured.area_px, predicted.area_px, 0.02 * predicted.area_px);
  // The outline lives in the texture's alpha: the bare wing grids cover far more,
  // so the 2 % above really measures the alpha cut.
  scene::Model uncut = wings;
  for (scene::Material& m : uncut.materials) m.alpha_cutoff = 0.0f;
  const Silhouette grid = predict_silhouette(
      uncut, scene::node_world_transforms(uncut, a.binding, pose), frame.camera, kW, kH, 1);
  std::cout << "wing grids without the alpha cut: " << grid.area_px << " px\n";
  EXPECT_LT(measured.area_px, 0.9 * grid.area_px);
  EXPECT_NEAR(measured.x_px, predicted.x_px, 1.0);
  EXPECT_NEAR(measured.y_px, predicted.y_px, 1.0);
  // Nothing may reach the image border (the framing holds the whole span).
  for (int x = 0; x < kW; ++x) {
    ASSERT_EQ(alpha_at_pixel(image, x, 0), 0);
    ASSERT_EQ(alpha_at_pixel(image, x, kH - 1), 0);
  }
  for (int y = 0; y < kH; ++y) {
    ASSERT_EQ(alpha_at_pixel(image, 0, y), 0);
    ASSERT_EQ(alpha_at_pixel(image, kW - 1, y), 0);
  }
}

// The planform the flight uses with butterfly.wing_shape = "mesh"
// (scene/wing_planform.h) states the area the top view's pixels cover: one
// sample a pixel (no MSAA), so each pixel counts where its centre falls, as
// the planform's cells do. 0.1 mm a pixel: 1,440 x 960 px over 0.144 m.
// Tolerance 1 % (the issue's): the GPU samples the alpha texture filtered,
// the planform its nearest texel.
TEST(WingPlanformGLTest, TheMeshPlanformsAreaIsTheTopViewsPixelCount) {
  constexpr int kW = 1440, kH = 960;
  constexpr double kHalfWidthM = 0.072;
  const TopView view = render_top_view(kW, kH, kHalfWidthM, 0);
  std::size_t covered = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) covered += alpha_at_pixel(view.image, x, y) >= 128;
  const double m2_per_px = (2 * kHalfWidthM / kW) * (2 * kHalfWidthM / kW);
  const scene::WingPlanforms p = scene::measure_wing_planforms(asset().model, asset().binding);
  const double stated = p.left.area_m2 + p.right.area_m2;
  std::cout << "both wings from above: " << covered * m2_per_px * 1e4
            << " cm^2 of pixels, the mesh planform states " << stated * 1e4 << " cm^2 (spans "
            << p.left.span_m * 1e3 << ", " << p.right.span_m * 1e3 << " mm)\n";
  EXPECT_NEAR(covered * m2_per_px, stated, 0.01 * stated);
}

// --- (c) upstroke vs downstroke ------------------------------------------------------

// Seen from straight behind (or in front) the wing planes contain the view axis
// (they turn about the body's long axis), so they are edge-on; the side view sees
// them at their best. Camera 0.35 m out on +X (the butterfly's left), level with
// the body, looking at it; only the near (left) wing is drawn so nothing overlaps.
// The upstroke pose carries φ_up nose-up as the physics would, the downstroke φ_down = 0.
// Tolerances: centroid height within 1 px of the projection, area within 3 %;
// the sign: above the projected body origin at +60°, below at -60°, by at least a
// quarter of the projected hinge-to-tip rise (sin 60° x 0.055 m).
TEST(WingStrokeGLTest, SideViewWingPixelsRiseAndFallWithTheta) {
  constexpr int kW = 320, kH = 240;
  const Asset& a = asset();
  const scene::Model left_wing = with_meshes_where(
      a.model, [&](int n) { return is_in_subtree(a.model, n, a.binding.left_wing); });
  ASSERT_EQ(count_meshes(left_wing), 1);
  io::SceneConfig sc = io::load_scene(std::nullopt, {});
  const scene::FrameSettings settings = transparent_settings(sc, kW, kH);
  const double theta = 60.0 * std::numbers::pi / 180.0;
  const double phi_up = sc.flight.stroke.phi_up_rad;
  anim::Track track;

  scene::CameraView camera;
  camera.position_m = {0.35f, 0.0f, 0.0f};
  camera.view = glm::lookAt(camera.position_m, glm::vec3(0), glm::vec3(0, 1, 0));
  camera.projection = glm::perspective(glm::radians(35.0f), float(kW) / kH, 0.02f, 10.0f);
  const double px_per_m_at_body = kH / (2.0 * 0.35 * std::tan(glm::radians(17.5)));

  const auto context = render::create_gl_context(render::GlBackend::osmesa);
  render::Renderer renderer(*context, left_wing, {kW, kH, 4});
  double centroid_y[2] = {0, 0};
  for (int stroke = 0; stroke < 2; ++stroke) {
    const bool up = stroke == 0;
    const anim::Pose pose = still_pose(up ? theta : -theta, up ? phi_up : 0.0);
    scene::FrameDrawList frame =
        scene::build_frame(left_wing, a.binding, track, pose, pose, settings);
    frame.camera = camera;
    const Silhouette measured = measure(renderer.render(frame));
    const std::vector<glm::mat4> world = scene::node_world_transforms(left_wing, a.binding, pose);
    const Silhouette predicted = predict_silhouette(left_wing, world, camera, kW, kH, 24);
    const glm::dvec2 body_px =
        project_px(camera, glm::dvec3(world[static_cast<std::size_t>(a.binding.body)][3]), kW, kH);
    SCOPED_TRACE(std::string(up ? "theta +60 (upstroke)" : "theta -60 (downstroke)") + ": " +
                 describe("measured", measured) + "; " + describe("predicted", predicted) +
                 "; body centre at y " + std::to_string(body_px.y));
    std::cout << (up ? "theta +60: " : "theta -60: ") << describe("measured", measured) << "; "
              << describe("predicted", predicted) << "; body centre y " << body_px.y << "\n";
    ASSERT_GT(predicted.area_px, 500.0);
    EXPECT_NEAR(measured.area_px, predicted.area_px, 0.03 * predicted.area_px);
    EXPECT_NEAR(measured.y_px, predicted.y_px, 1.0);
    EXPECT_NEAR(measured.x_px, predicted.x_px, 1.0);
    const double min_offset_px = 0.25 * std::sin(theta) * 0.055 * px_per_m_at_body;
    const double offset_up_px = body_px.y - measured.y_px;  // image y grows downwards
    if (up)
      EXPECT_GT(offset_up_px, min_offset_px) << "upstroke wing should be above the body";
    else
      EXPECT_LT(offset_up_px, -min_offset_px) << "downstroke wing should be below the body";
    centroid_y[stroke] = measured.y_px;
  }
  EXPECT_LT(centroid_y[0], centroid_y[1]);
}

}  // namespace
}  // namespace papilio::golden
