// Instanced drawing (render/model/instances.h): a crowd's items become one group per
// mesh (and winding and stand-in), the items outside a view are left out,
// and what is left out changes no pixel.

#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/gl/gl_context.h"
#include "render/model/gpu_model.h"
#include "render/model/instances.h"
#include "render/renderer.h"
#include "render/test_scenes.h"

namespace papilio::render {
namespace {

using testing::square_model;

// 100 squares in a 10 x 10 grid 3 m below a top-down camera, and 100 more behind it.
scene::FrameDrawList crowd(bool with_hidden) {
  scene::FrameDrawList f;
  f.camera = testing::top_down_camera(3.0f, glm::perspective(0.8f, 1.0f, 0.1f, 50.0f));
  f.environment.style = scene::EnvironmentStyle::checker;
  f.environment.ground_height_m = -0.5f;
  for (int k = 0; k < 100; ++k) {
    const glm::vec3 at(0.25f * static_cast<float>(k % 10 - 5), 0.0f,
                       0.25f * static_cast<float>(k / 10 - 5));
    scene::DrawItem item;
    item.mesh = 0;
    item.model_to_world = glm::translate(glm::mat4(1.0f), at);
    item.tint = glm::vec3(0.5f + 0.005f * static_cast<float>(k), 1.0f, 1.0f);
    item.butterfly = k;
    f.items.push_back(item);
    if (with_hidden) {
      item.model_to_world = glm::translate(glm::mat4(1.0f), at + glm::vec3(0, 30.0f, 0));
      f.items.push_back(item);  // above the camera, looking down: never seen
    }
  }
  return f;
}

TEST(InstancesGLTest, ACrowdIsOneDrawPerMeshAndLeavesOutWhatTheViewCannotSee) {
  const auto context = create_gl_context(GlBackend::osmesa);
  context->make_current();
  const scene::Model model = square_model(0.1f, glm::vec4(0.8f, 0.2f, 0.2f, 1.0f));
  detail::GpuModel gpu(model, 4096);
  detail::InstanceBuffer instances;
  const scene::FrameDrawList f = crowd(true);
  const glm::mat4 world_to_clip = f.camera.projection * f.camera.view;
  const auto groups = instances.fill(gpu, f, world_to_clip, 256);
  ASSERT_EQ(groups.size(), 1u);     // one mesh, one winding: one instanced draw
  EXPECT_EQ(groups[0].count, 100);  // the 100 above the camera are culled
  EXPECT_EQ(groups[0].first, 0);
  // Squares whose centres lie just outside the view's edge but whose boxes
  // reach into it are drawn; those wholly outside are not.
  const float edge_m = 3.0f * std::tan(0.4f);  // the view's half width on the ground
  scene::FrameDrawList edges;
  edges.camera = f.camera;
  for (const float x : {edge_m + 0.03f, edge_m + 0.08f, -edge_m - 0.03f, -edge_m - 0.08f}) {
    scene::DrawItem item;
    item.model_to_world = glm::translate(glm::mat4(1.0f), glm::vec3(x, 0.0f, 0.0f));
    edges.items.push_back(item);
  }
  const auto edge_groups = instances.fill(gpu, edges, world_to_clip, 256);
  ASSERT_EQ(edge_groups.size(), 1u);
  EXPECT_EQ(edge_groups[0].count, 2);  // the two within 5 cm (half the square's side)
  // A mirrored instance is its own draw (its winding flips).
  scene::FrameDrawList mirrored = f;
  mirrored.items[0].model_to_world =
      glm::scale(mirrored.items[0].model_to_world, glm::vec3(-1.0f, 1.0f, 1.0f));
  const auto two = instances.fill(gpu, mirrored, world_to_clip, 256);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].count + two[1].count, 100);
  EXPECT_TRUE(two[0].mirrored != two[1].mirrored);
}

TEST(InstancesGLTest, CulledItemsChangeNoPixelAndEachKeepsItsTint) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = square_model(0.1f, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  Renderer renderer(*context, model, {192, 192, 4});
  const Image seen = renderer.render(crowd(false));
  const Image with_hidden = renderer.render(crowd(true));
  EXPECT_EQ(seen.rgba, with_hidden.rgba);
  // Lit flat, each square shows its colour times its own tint: red 0.8 x (0.5 + 0.005 k).
  scene::FrameDrawList flat = crowd(false);
  testing::make_lighting_flat(flat);
  flat.environment.shadows = false;
  const Image image = renderer.render(flat);
  const glm::mat4 world_to_clip = flat.camera.projection * flat.camera.view;
  for (int k : {0, 37, 99}) {
    const glm::vec4 c = world_to_clip * flat.items[static_cast<std::size_t>(k)].model_to_world[3];
    const int x = static_cast<int>((c.x / c.w * 0.5f + 0.5f) * 192.0f);
    const int y = static_cast<int>((0.5f - c.y / c.w * 0.5f) * 192.0f);  // rows top first
    const std::uint8_t* p = testing::pixel(image, x, y);
    EXPECT_NEAR(p[0], testing::srgb_byte(0.8f * (0.5f + 0.005f * static_cast<float>(k))), 1)
        << "square " << k;
    EXPECT_NEAR(p[1], testing::srgb_byte(0.8f), 1) << "square " << k;
  }
}

// A square of side 0.1 m as n x n quads: clustering gives it a far stand-in.
scene::Model grid_square_model(int n, glm::vec4 color_linear) {
  scene::Model model = square_model(0.1f, color_linear);
  scene::Mesh& mesh = model.meshes[0];
  mesh.vertices.clear();
  mesh.indices.clear();
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      scene::Vertex v;
      v.position = {0.1f * (static_cast<float>(i) / static_cast<float>(n) - 0.5f), 0.0f,
                    0.1f * (static_cast<float>(j) / static_cast<float>(n) - 0.5f)};
      v.normal = {0.0f, 1.0f, 0.0f};
      mesh.vertices.push_back(v);
    }
  const auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      for (std::uint32_t k :
           {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)})
        mesh.indices.push_back(k);
  return model;
}

TEST(InstancesGLTest, AFarCrowdIsOneBatchAndEachKeepsItsTint) {
  const auto context = create_gl_context(GlBackend::osmesa);
  context->make_current();
  const scene::Model model = grid_square_model(8, glm::vec4(0.8f, 0.8f, 0.8f, 1.0f));
  detail::GpuModel gpu(model, 4096, true);
  ASSERT_GE(gpu.mesh(0).far, 0);  // clustered
  const std::size_t source_indices = gpu.far_source(gpu.mesh(0).far).indices.size();
  ASSERT_LT(source_indices, model.meshes[0].indices.size() / 2);
  detail::InstanceBuffer instances;
  scene::FrameDrawList f = crowd(true);
  f.far_stand_ins = true;
  const glm::mat4 world_to_clip = f.camera.projection * f.camera.view;
  const auto groups = instances.fill(gpu, f, world_to_clip, 192);  // each ~5 px in radius: far
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_TRUE(groups[0].far);
  EXPECT_EQ(groups[0].count, 100);
  EXPECT_EQ(groups[0].first_index, 0);
  EXPECT_EQ(static_cast<std::size_t>(groups[0].index_count), 100 * source_indices);
  EXPECT_TRUE(groups[0].batched);
  // Drawn as one batch, each square still shows its own tint at its centre,
  // turned, stretched and mirrored ones too, and covers what the instanced
  // full meshes cover.
  RenderSettings settings{192, 192, 4};
  settings.far_stand_ins = true;
  Renderer renderer(*context, model, settings);
  scene::FrameDrawList flat = crowd(false);
  flat.items[37].model_to_world =
      glm::scale(glm::rotate(flat.items[37].model_to_world, 0.5f, glm::vec3(0, 1, 0)),
                 glm::vec3(1.5f, 1.0f, 0.7f));
  flat.items[99].model_to_world =
      glm::scale(flat.items[99].model_to_world, glm::vec3(-1.0f, 1.0f, 1.0f));
  testing::make_lighting_flat(flat);
  flat.environment.shadows = false;
  flat.environment.transparent = true;
  const Image full = renderer.render(flat);  // far_stand_ins off: every mesh whole, instanced
  flat.far_stand_ins = true;
  const Image image = renderer.render(flat);
  auto covered = [](const Image& im) {
    int n = 0;
    for (std::size_t i = 3; i < im.rgba.size(); i += 4) n += im.rgba[i] > 127 ? 1 : 0;
    return n;
  };
  EXPECT_GT(covered(full), 1000);
  // Clustering pulls the outline in by up to half a cell (4 cells here):
  // measured 13 % less; a batch misplaced, turned or scaled wrongly is off far more.
  EXPECT_NEAR(covered(image), covered(full), 0.2 * covered(full));
  EXPECT_LT(covered(image), covered(full));
  for (int k : {0, 37, 99}) {
    const glm::vec4 c = world_to_clip * flat.items[static_cast<std::size_t>(k)].model_to_world[3];
    const int x = static_cast<int>((c.x / c.w * 0.5f + 0.5f) * 192.0f);
    const int y = static_cast<int>((0.5f - c.y / c.w * 0.5f) * 192.0f);
    const std::uint8_t* p = testing::pixel(image, x, y);
    EXPECT_NEAR(p[0], testing::srgb_byte(0.8f * (0.5f + 0.005f * static_cast<float>(k))), 1)
        << "square " << k;
    EXPECT_NEAR(p[1], testing::srgb_byte(0.8f), 1) << "square " << k;
  }
}

}  // namespace
}  // namespace papilio::render
