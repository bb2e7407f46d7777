#include "scene/depth_of_field.h"

#include <cmath>
#include <numbers>

namespace papilio::scene {

double aperture_radius_m(const Lens& lens, double vertical_fov_rad) {
  if (!(lens.f_stop > 0)) return 0.0;
  const double focal_m = 0.5e-3 * lens.sensor_height_mm / std::tan(0.5 * vertical_fov_rad);
  return focal_m / (2.0 * lens.f_stop);
}

std::vector<CameraView> aperture_views(const CameraView& centre, const glm::dvec3& focus_m,
                                       double radius_m, int count) {
  std::vector<CameraView> views;
  const glm::dmat4 view(centre.view);
  // Distance to the focus plane along the view axis (camera looks down -z).
  const double focus = std::max(-(view * glm::dvec4(focus_m, 1.0)).z, 1e-3);
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < count; ++k) {
    const double r = radius_m * std::sqrt((k + 0.5) / count), a = golden * k;
    const glm::dvec2 o(r * std::cos(a), r * std::sin(a));  // in the camera's x (right), y (up)
    // Move the eye by o, then shear x += o.x (-z) / S (and y likewise), which
    // puts every point at depth S back where the centre view projects it.
    glm::dmat4 shift(1.0);
    shift[3] = glm::dvec4(-o.x, -o.y, 0.0, 1.0);
    glm::dmat4 shear(1.0);
    shear[2][0] = -o.x / focus;
    shear[2][1] = -o.y / focus;
    CameraView v = centre;
    v.view = glm::mat4(shear * shift * view);
    const glm::dmat4 to_world = glm::inverse(view);
    v.position_m = glm::vec3(to_world * glm::dvec4(o.x, o.y, 0.0, 1.0));
    views.push_back(v);
  }
  return views;
}

}  // namespace papilio::scene
