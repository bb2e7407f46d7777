#include "scene/studio_lights.h"

#include <cmath>

namespace papilio::scene {
namespace {

// A direction `elevation` above the camera's horizontal plane, at `azimuth`
// from the camera's line of sight turned back towards it (0: from the
// camera, +90°: from its right, 180°: from behind the subject).
glm::vec3 from_camera(const glm::mat4& view, float azimuth_deg, float elevation_deg) {
  // Rows of the view's rotation are the camera's axes in world space.
  const glm::vec3 right(view[0][0], view[1][0], view[2][0]);
  const glm::vec3 back(view[0][2], view[1][2], view[2][2]);  // towards the camera
  glm::vec3 back_level(back.x, 0.0f, back.z);
  // A camera looking straight down: its up vector gives the level direction.
  if (glm::dot(back_level, back_level) < 1e-6f) back_level = {view[0][1], 0.0f, view[2][1]};
  if (glm::dot(back_level, back_level) < 1e-6f) back_level = {0.0f, 0.0f, 1.0f};
  back_level = glm::normalize(back_level);
  glm::vec3 right_level = glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), back_level);
  if (glm::dot(right_level, right) < 0.0f) right_level = -right_level;
  const float a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
  const glm::vec3 level = std::cos(a) * back_level + std::sin(a) * right_level;
  return glm::normalize(std::cos(e) * level + glm::vec3(0.0f, std::sin(e), 0.0f));
}

}  // namespace

void place_studio_lights(FrameDrawList& f) {
  const glm::mat4& view = f.camera.view;
  f.sun.direction_to_sun = from_camera(view, -45.0f, 40.0f);
  const glm::vec3 key = f.sun.color_linear * f.sun.intensity;
  f.extra_lights[0] = {from_camera(view, 70.0f, 10.0f), kStudioFillRatio * key};
  f.extra_lights[1] = {from_camera(view, 180.0f, 35.0f), kStudioRimRatio * key};
}

}  // namespace papilio::scene
