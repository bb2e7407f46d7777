// Bad sizes, sample counts, models and draw lists are InputErrors that name
// the value and the allowed range.

#include <gtest/gtest.h>

#include "base/input_error.h"
#include "render/renderer.h"
#include "render/test_scenes.h"

namespace papilio::render {
namespace {

std::string input_error_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

TEST(ValidationGLTest, InvalidSizeThrowsInputErrorNamingSizeAndRange) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(1.0f));
  const RenderSettings bad[] = {{0, 10, 4},  {10, 0, 4},       {-5, 10, 4},
                                {10, -1, 4}, {1000000, 10, 4}, {10, 1000000, 0}};
  for (const RenderSettings& settings : bad) {
    const std::string message =
        input_error_message([&] { Renderer renderer(*context, model, settings); });
    EXPECT_NE(message.find(std::to_string(settings.width) + "x" + std::to_string(settings.height)),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("1.."), std::string::npos) << message;
  }
}

TEST(ValidationGLTest, InvalidMsaaThrowsInputError) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(1.0f));
  EXPECT_NE(input_error_message([&] {
              Renderer r(*context, model, {16, 16, -1});
            }).find("msaa -1"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] {
              Renderer r(*context, model, {16, 16, 1000});
            }).find("GL_MAX_SAMPLES"),
            std::string::npos);
  Renderer single(*context, model, {16, 16, 1});
  EXPECT_EQ(single.samples(), 0);
  Renderer multi(*context, model, {16, 16, 4});
  EXPECT_GE(multi.samples(), 4);
}

TEST(ValidationGLTest, BadModelThrowsInputError) {
  const auto context = create_gl_context(GlBackend::osmesa);
  scene::Model model = testing::square_model(1.0f, glm::vec4(1.0f));
  model.meshes[0].indices.back() = 99;
  EXPECT_NE(input_error_message([&] {
              Renderer r(*context, model, {16, 16, 0});
            }).find("vertex index 99"),
            std::string::npos);
  model = testing::square_model(1.0f, glm::vec4(1.0f));
  model.materials[0].texture = 3;
  EXPECT_NE(input_error_message([&] {
              Renderer r(*context, model, {16, 16, 0});
            }).find("texture 3"),
            std::string::npos);
}

TEST(ValidationGLTest, BadDrawListThrowsInputError) {
  const auto context = create_gl_context(GlBackend::osmesa);
  const scene::Model model = testing::square_model(1.0f, glm::vec4(1.0f));
  Renderer renderer(*context, model, {16, 16, 0});
  scene::FrameDrawList frame;
  frame.items.push_back({5, glm::mat4(1.0f)});
  EXPECT_NE(input_error_message([&] { renderer.render(frame); }).find("mesh 5"), std::string::npos);
  frame.items.clear();
  frame.sun.direction_to_sun = glm::vec3(0.0f);
  EXPECT_NE(input_error_message([&] { renderer.render(frame); }).find("direction_to_sun"),
            std::string::npos);
  // The renderer is still usable after a rejected frame.
  frame.sun.direction_to_sun = {0.0f, 1.0f, 0.0f};
  EXPECT_EQ(renderer.render(frame).rgba.size(), 16u * 16u * 4u);
}

}  // namespace
}  // namespace papilio::render
