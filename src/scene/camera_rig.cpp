#include "scene/camera_rig.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "base/input_error.h"

namespace papilio::scene {

std::string_view camera_mode_name(CameraMode mode) {
  switch (mode) {
    case CameraMode::follow:
      return "follow";
    case CameraMode::side:
      return "side";
    case CameraMode::fixed:
      return "fixed";
    case CameraMode::static_:
      return "static";
    case CameraMode::orbit:
      return "orbit";
    case CameraMode::file:
      return "file";
  }
  return "?";
}

std::optional<CameraMode> parse_camera_mode(std::string_view name) {
  for (CameraMode m : {CameraMode::follow, CameraMode::side, CameraMode::fixed, CameraMode::static_,
                       CameraMode::orbit, CameraMode::file})
    if (camera_mode_name(m) == name) return m;
  return std::nullopt;
}

glm::dvec3 tracked_point_m(const anim::Pose& pose, double lag_s, double period_s) {
  // The beat mean sits half a period behind the body; move it forward by the
  // mean velocity so it trails by lag_s instead, without the wing-beat bob.
  return pose.beat_mean_position_m + pose.beat_mean_velocity_m_s * (0.5 * period_s - lag_s);
}

double flight_heading_rad(const anim::Pose& pose) {
  // Weight of the velocity's direction: 1/2 at 0.3 m/s. In a banked turn the
  // body's heading swings some 25° within a beat; the beat mean does not.
  constexpr double kSpeedScaleM_S = 0.3;
  const glm::dvec3 v = pose.beat_mean_velocity_m_s;
  const double speed2 = v.x * v.x + v.z * v.z;
  if (speed2 == 0.0) return pose.body_heading_rad;
  const double w = speed2 / (speed2 + kSpeedScaleM_S * kSpeedScaleM_S);
  const double speed = std::sqrt(speed2);
  const double x = w * v.x / speed + (1 - w) * std::sin(pose.body_heading_rad);
  const double z = w * v.z / speed + (1 - w) * std::cos(pose.body_heading_rad);
  return std::atan2(x, z);
}

double span_screen_fraction(double span_m, double distance_m, double vertical_fov_rad,
                            double aspect) {
  return span_m / (2 * distance_m * std::tan(0.5 * vertical_fov_rad) * aspect);
}

namespace {

constexpr double kMinFovDeg = 0.1, kMaxFovDeg = 120.0;

struct Aim {
  glm::dvec3 eye{0.0};
  glm::dvec3 look_at{0.0};
  double vertical_fov_deg = 35.0;
};

// The file camera at physics time t: translation and field of view LINEAR,
// rotation slerped between the keys around t, held outside them.
CameraKey file_camera_at(const std::vector<CameraKey>& keys, double t) {
  if (keys.size() == 1 || t <= keys.front().t_s) return keys.front();
  if (t >= keys.back().t_s) return keys.back();
  const auto after = std::lower_bound(keys.begin(), keys.end(), t,
                                      [](const CameraKey& k, double time) { return k.t_s < time; });
  const CameraKey& a = *(after - 1);
  const CameraKey& b = *after;
  const double f = (t - a.t_s) / (b.t_s - a.t_s);
  if (f <= 0) return a;
  if (f >= 1) return b;
  const glm::dquat qa = glm::quat_cast(glm::dmat3(a.camera_to_world));
  const glm::dquat qb = glm::quat_cast(glm::dmat3(b.camera_to_world));
  CameraKey k;
  k.t_s = t;
  k.camera_to_world = glm::mat4_cast(glm::slerp(qa, qb, f));
  k.camera_to_world[3] = glm::mix(a.camera_to_world[3], b.camera_to_world[3], f);
  k.vertical_fov_deg = a.vertical_fov_deg + (b.vertical_fov_deg - a.vertical_fov_deg) * f;
  return k;
}

// A vector in the flight's frame (x left, y up, z along the heading) in world axes.
glm::dvec3 in_flight_frame(const glm::dvec3& v, double heading_rad) {
  if (heading_rad == 0.0) return v;  // exactly: a planar flight's camera is unchanged
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  return {c * v.x + s * v.z, v.y, -s * v.x + c * v.z};
}

// The distance at which the span covers `fraction` of the frame width.
double distance_for(const CameraSettings& s, double fraction, double aspect) {
  return s.subject_span_m /
         (2 * fraction * std::tan(glm::radians(0.5 * s.vertical_fov_deg)) * aspect);
}

Aim aim(const CameraSettings& s, const anim::Pose& pose, double period_s, double aspect) {
  Aim a;
  a.vertical_fov_deg = s.vertical_fov_deg;
  switch (s.mode) {
    case CameraMode::follow: {
      a.look_at = tracked_point_m(pose, s.follow_lag_s, period_s);
      glm::dvec3 offset = s.follow_offset_m;
      if (s.follow_screen_fraction > 0)
        offset *= distance_for(s, s.follow_screen_fraction, aspect) / glm::length(offset);
      a.eye = a.look_at + in_flight_frame(offset, flight_heading_rad(pose));
      break;
    }
    case CameraMode::side: {
      a.look_at = tracked_point_m(pose, 0.0, period_s);
      const double up = glm::radians(s.side_elevation_deg);
      const double ahead = glm::radians(s.side_azimuth_deg);
      // To the right (-x in the flight's frame), turned ahead and raised.
      const glm::dvec3 offset =
          s.side_distance_m *
          glm::dvec3(-std::cos(up) * std::cos(ahead), std::sin(up), std::cos(up) * std::sin(ahead));
      a.eye = a.look_at + in_flight_frame(offset, flight_heading_rad(pose));
      break;
    }
    case CameraMode::fixed: {
      a.eye = s.fixed_position_m;
      a.look_at = pose.body_position_m;
      if (s.hold_screen_fraction > 0) {
        const double d = glm::length(a.look_at - a.eye);
        const double tan_half =
            s.subject_span_m / (2 * s.hold_screen_fraction * std::max(d, 1e-6) * aspect);
        a.vertical_fov_deg =
            std::clamp(glm::degrees(2 * std::atan(tan_half)), kMinFovDeg, kMaxFovDeg);
      }
      break;
    }
    case CameraMode::static_:
      a.eye = s.fixed_position_m;
      a.look_at = s.static_target_m;
      break;
    case CameraMode::orbit: {
      a.look_at = tracked_point_m(pose, 0.0, period_s);
      const double turn = 2 * std::numbers::pi * pose.t_s / s.orbit_period_s;
      const double up = glm::radians(s.orbit_elevation_deg);
      // Starts behind the butterfly (-z) and turns counter-clockwise seen from above.
      a.eye =
          a.look_at + s.orbit_radius_m * glm::dvec3(-std::cos(up) * std::sin(turn), std::sin(up),
                                                    -std::cos(up) * std::cos(turn));
      break;
    }
    case CameraMode::file:
      break;  // file_camera_at: no aim, the keys are the camera
  }
  return a;
}

const char* key_that_moves(CameraMode mode) {
  switch (mode) {
    case CameraMode::fixed:
    case CameraMode::static_:
      return "camera.fixed_position_m";
    case CameraMode::follow:
      return "camera.follow_offset_m";
    case CameraMode::side:
      return "camera.side_elevation_deg";
    case CameraMode::orbit:
      return "camera.orbit_elevation_deg";
    case CameraMode::file:
      return "camera.file";
  }
  return "camera.mode";
}

}  // namespace

namespace {
bool aimable_at(const CameraSettings& s, const anim::Pose& pose, double period_s) {
  const Aim a = aim(s, pose, period_s, 1.0);
  const glm::dvec3 d = a.look_at - a.eye;
  // glm::lookAt with +Y up needs a horizontal part in the view direction.
  return std::isfinite(glm::length(d)) && std::hypot(d.x, d.z) > 1e-6 * (1.0 + glm::length(d));
}

[[noreturn]] void throw_unaimable(const CameraSettings& s, const anim::Track& track,
                                  std::size_t index, const std::string& why) {
  const std::int64_t frame = track.first_frame + static_cast<std::int64_t>(index);
  throw InputError("at frame " + std::to_string(frame) +
                   " (t = " + std::to_string(track.poses[index].t_s) + " s)" + why + " the " +
                   std::string(camera_mode_name(s.mode)) +
                   " camera is on its target or straight above or below it, so it cannot be "
                   "aimed; move it (" +
                   key_that_moves(s.mode) + ")");
}
}  // namespace

void check_camera_views(const CameraSettings& s, const anim::Track& track, double period_s) {
  if (s.mode == CameraMode::file) return;  // a file camera is aimed by its keys
  for (std::size_t i = 0; i < track.poses.size(); ++i)
    if (!aimable_at(s, track.poses[i], period_s)) throw_unaimable(s, track, i, "");
}

void check_camera_views(const CameraSettings& s, const anim::Track& track, double period_s,
                        std::span<const std::int64_t> frames, std::span<const int> neighbours) {
  if (s.mode == CameraMode::file) return;
  const auto index_of = [&track](std::int64_t frame) -> std::optional<std::size_t> {
    const std::int64_t i = frame - track.first_frame;
    if (i < 0 || i >= static_cast<std::int64_t>(track.poses.size())) return std::nullopt;
    return static_cast<std::size_t>(i);
  };
  // Every rendered frame first, so a rendered frame is named as itself.
  for (const std::int64_t frame : frames) {
    const std::optional<std::size_t> own = index_of(frame);
    if (!own) throw std::logic_error("check_camera_views: a frame outside the track");
    if (!aimable_at(s, track.poses[*own], period_s)) throw_unaimable(s, track, *own, "");
  }
  for (const std::int64_t frame : frames) {
    for (const int step : neighbours) {
      const std::optional<std::size_t> near = index_of(frame + step);
      if (!near || aimable_at(s, track.poses[*near], period_s)) continue;
      throw_unaimable(s, track, *near,
                      ", which frame " + std::to_string(frame) + "'s motion passes look at,");
    }
  }
}

CameraView camera_view(const CameraSettings& s, const anim::Pose& pose, double period_s,
                       double aspect) {
  CameraView v;
  v.near_m = static_cast<float>(s.near_m);
  v.far_m = static_cast<float>(s.far_m);
  if (s.mode == CameraMode::file && !s.file_keys.empty()) {
    const CameraKey k = file_camera_at(s.file_keys, pose.t_s);
    v.position_m = glm::vec3(k.camera_to_world[3]);
    v.vertical_fov_rad = static_cast<float>(glm::radians(k.vertical_fov_deg));
    v.view = glm::mat4(glm::inverse(k.camera_to_world));
    v.projection =
        glm::mat4(glm::perspective(glm::radians(k.vertical_fov_deg), aspect, s.near_m, s.far_m));
    return v;
  }
  const Aim a = aim(s, pose, period_s, aspect);
  v.position_m = glm::vec3(a.eye);
  v.vertical_fov_rad = static_cast<float>(glm::radians(a.vertical_fov_deg));
  // Built in double, then rounded: keeps precision far along the flight (z ~ 70 m).
  v.view = glm::mat4(glm::lookAt(a.eye, a.look_at, glm::dvec3(0.0, 1.0, 0.0)));
  v.projection =
      glm::mat4(glm::perspective(glm::radians(a.vertical_fov_deg), aspect, s.near_m, s.far_m));
  return v;
}

}  // namespace papilio::scene
