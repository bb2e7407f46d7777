#include "scene/camera_rig.h"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.h"

namespace papilio::scene {

std::string_view camera_mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::follow: return "follow";
    case CameraMode::side: return "side";
    case CameraMode::fixed: return "fixed";
  }
  return "?";
}

std::optional<CameraMode> parse_camera_mode(std::string_view name) {
  for (CameraMode m : {CameraMode::follow, CameraMode::side, CameraMode::fixed})
    if (camera_mode_name(m) == name) return m;
  return std::nullopt;
}

glm::dvec3 tracked_point_m(const anim::Pose& pose, double lag_s, double period_s) {
  // The beat mean sits half a period behind the body; move it forward by the
  // mean velocity so it trails by lag_s instead, without the wing-beat bob.
  return pose.beat_mean_position_m + pose.beat_mean_velocity_m_s * (0.5 * period_s - lag_s);
}

namespace {

struct Aim {
  glm::dvec3 eye{0.0};
  glm::dvec3 look_at{0.0};
};

Aim aim(const CameraSettings& s, const anim::Pose& pose, double period_s) {
  glm::dvec3 eye{0.0}, look_at{0.0};
  switch (s.mode) {
    case CameraMode::follow:
      look_at = tracked_point_m(pose, s.follow_lag_s, period_s);
      eye = look_at + s.follow_offset_m;
      break;
    case CameraMode::side:
      look_at = tracked_point_m(pose, 0.0, period_s);
      eye = look_at - glm::dvec3(s.side_distance_m, 0.0, 0.0);
      break;
    case CameraMode::fixed:
      eye = s.fixed_position_m;
      look_at = pose.body_position_m;
      break;
  }
  return {eye, look_at};
}

}  // namespace

void check_camera_views(const CameraSettings& s, const anim::Track& track, double period_s) {
  for (std::size_t i = 0; i < track.poses.size(); ++i) {
    const Aim a = aim(s, track.poses[i], period_s);
    const glm::dvec3 d = a.look_at - a.eye;
    // glm::lookAt with +Y up needs a horizontal part in the view direction.
    const bool aimable =
        std::isfinite(glm::length(d)) && std::hypot(d.x, d.z) > 1e-6 * (1.0 + glm::length(d));
    if (aimable) continue;
    const std::int64_t frame = track.first_frame + static_cast<std::int64_t>(i);
    const char* key = s.mode == CameraMode::fixed    ? "camera.fixed_position_m"
                      : s.mode == CameraMode::follow ? "camera.follow_offset_m"
                                                     : "camera.side_distance_m";
    throw InputError(
        "at frame " + std::to_string(frame) + " (t = " + std::to_string(track.poses[i].t_s) +
        " s) the " + std::string(camera_mode_name(s.mode)) +
        " camera is on the butterfly or straight above or below it, so it cannot be aimed; "
        "move it (" +
        key + ")");
  }
}

CameraView camera_view(const CameraSettings& s, const anim::Pose& pose, double period_s,
                       double aspect) {
  const Aim a = aim(s, pose, period_s);
  const glm::dvec3 eye = a.eye, look_at = a.look_at;
  CameraView v;
  v.position_m = glm::vec3(eye);
  v.vertical_fov_rad = static_cast<float>(glm::radians(s.vertical_fov_deg));
  v.near_m = static_cast<float>(s.near_m);
  v.far_m = static_cast<float>(s.far_m);
  // Built in double, then rounded: keeps precision far along the flight (z ~ 70 m).
  v.view = glm::mat4(glm::lookAt(eye, look_at, glm::dvec3(0.0, 1.0, 0.0)));
  v.projection =
      glm::mat4(glm::perspective(glm::radians(s.vertical_fov_deg), aspect, s.near_m, s.far_m));
  return v;
}

}  // namespace papilio::scene
