#pragma once
// Where a frame's camera sees a world point, from the camera its sidecar
// (render --sidecar) records: world_to_camera, then the pinhole intrinsics.
// Shared by the tests that check a pass or a shadow against a projection.

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace papilio::testing {

// The pixel position (x right, y down from the top-left corner) where
// `sidecar`'s camera sees the world point `p` (m).
inline glm::dvec2 project_to_pixel(const nlohmann::json& sidecar, const glm::dvec3& p) {
  const auto& w = sidecar["camera"]["extrinsics"]["world_to_camera"];
  glm::dvec3 c(0.0);
  for (int r = 0; r < 3; ++r)
    c[r] = w[r][0].get<double>() * p.x + w[r][1].get<double>() * p.y + w[r][2].get<double>() * p.z +
           w[r][3].get<double>();
  const auto& k = sidecar["camera"]["intrinsics"];
  return {k["cx_px"].get<double>() + k["fx_px"].get<double>() * c.x / -c.z,
          k["cy_px"].get<double>() - k["fy_px"].get<double>() * c.y / -c.z};
}

}  // namespace papilio::testing
