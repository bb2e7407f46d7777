#pragma once
// Cameras that watch the flight: follow (a chase camera that lags a
// little), side (tracks the flight from the side, the paper's Fig. 4 as an
// animation), fixed (a point in the world watching it pass).

#include <optional>
#include <string_view>

#include <glm/glm.hpp>

#include "anim/track.h"
#include "scene/draw_list.h"

namespace papilio::scene {

enum class CameraMode { follow, side, fixed };

std::string_view camera_mode_name(CameraMode mode);
std::optional<CameraMode> parse_camera_mode(std::string_view name);

struct CameraSettings {
  CameraMode mode = CameraMode::follow;
  double vertical_fov_deg = 35.0;
  // follow: offset from the tracked point, in world axes (x left, y up, z forward).
  glm::dvec3 follow_offset_m{0.18, 0.10, -0.42};
  // How far the follow camera's aim trails the beat-averaged body, in seconds.
  double follow_lag_s = 0.02;
  // side: distance along -x (the butterfly's right), so the flight runs left to
  // right on screen as in the paper's Fig. 4.
  double side_distance_m = 1.0;
  // fixed: where the camera stands; by default beside the path the default
  // flight passes about 10 s in.
  glm::dvec3 fixed_position_m{0.6, -2.45, 34.6};
  double near_m = 0.02;
  double far_m = 400.0;
};

// The point the camera tracks at this pose: the beat-averaged body position,
// moved along the mean velocity so it trails the body by the lag.
glm::dvec3 tracked_point_m(const anim::Pose& pose, double lag_s, double stroke_period_s);

// Throws InputError naming the first frame whose camera cannot be aimed: it
// sits on its target, or straight above or below it (a fixed camera the
// butterfly passes under), and the key to change. Run before any output.
void check_camera_views(const CameraSettings& settings, const anim::Track& track, double period_s);

CameraView camera_view(const CameraSettings& settings, const anim::Pose& pose,
                       double stroke_period_s, double aspect_ratio);

}  // namespace papilio::scene
