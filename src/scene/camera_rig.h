#pragma once
// Cameras that watch the flight and keep it framed:
// - follow: a chase camera behind the flight's heading, at the distance where
//   the wingspan spans a set share of the frame width, lagging the
//   beat-averaged body so the wing-beat bob does not shake the shot;
// - side: abeam of the flight to its right, a little above and ahead, so the
//   wings show their faces (the paper's Fig. 4 as an animation);
// - fixed: a tripod at a point in the world that pans and tilts to keep the
//   butterfly centred, and optionally zooms to hold its screen size;
// - static: the same tripod, never turning (it looks at one point);
// - orbit: circles the butterfly at a radius and period (a turntable);
// - file: an animated camera from a DCC file (a shot laid out in Blender).

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "anim/track.h"
#include "scene/depth_of_field.h"
#include "scene/draw_list.h"

namespace papilio::scene {

enum class CameraMode { follow, side, fixed, static_, orbit, file };

// One key of a camera read from a DCC file (io/model/camera_import.h).
struct CameraKey {
  double t_s = 0;                   // physics time (the clip's key time / time scale)
  glm::dmat4 camera_to_world{1.0};  // looks down its local -Z, +Y up
  double vertical_fov_deg = 35.0;
};

std::string_view camera_mode_name(CameraMode mode);
std::optional<CameraMode> parse_camera_mode(std::string_view name);

struct CameraSettings {
  CameraMode mode = CameraMode::follow;
  double vertical_fov_deg = 35.0;
  // The butterfly's wingspan with the wings level (set from the model by the
  // clip set-up): what the framing sizes.
  double subject_span_m = 0.1;
  // follow: the direction from the tracked point to the camera in the flight's
  // frame (x left, y up, z along the heading), and its length when
  // follow_screen_fraction is 0.
  glm::dvec3 follow_offset_m{0.18, 0.10, -0.42};
  // follow: the wingspan's share of the frame width (0: keep the offset's length).
  double follow_screen_fraction = 1.0 / 3.0;
  // How far the follow camera's aim trails the beat-averaged body, in seconds.
  double follow_lag_s = 0.02;
  // side: distance from the tracked point; the camera stands to the flight's
  // right (the flight runs left to right on screen), raised by the elevation
  // and moved ahead by the azimuth.
  double side_distance_m = 0.8;
  double side_elevation_deg = 25.0;
  double side_azimuth_deg = 20.0;
  // fixed and static: where the camera stands; by default beside the path the
  // default flight passes about 10 s in.
  glm::dvec3 fixed_position_m{0.6, -2.45, 34.6};
  // fixed: zoom so the wingspan spans this share of the frame width (0: the
  // vertical_fov_deg); the field of view stays within [0.1°, 120°].
  double hold_screen_fraction = 0.0;
  // static: the point the never-turning camera looks at (where the default
  // flight passes it).
  glm::dvec3 static_target_m{0.0, -2.7, 33.4};
  // orbit: circles the tracked point at this radius, once per period
  // (counter-clockwise seen from above), at this elevation.
  double orbit_radius_m = 0.35;
  double orbit_period_s = 8.0;
  double orbit_elevation_deg = 15.0;
  // file: the camera's keys in time order (at least one), LINEAR between them.
  std::vector<CameraKey> file_keys;
  // Depth of field (camera.f_stop > 0), focused on the butterfly's body: the
  // frame is the mean of dof_samples views across the aperture (the motion
  // blur's sub-frames, one view each, when that is on).
  Lens lens;
  int dof_samples = 16;
  double near_m = 0.02;
  double far_m = 400.0;
};

// The point the camera tracks at this pose: the beat-averaged body position,
// moved along the mean velocity so it trails the body by the lag.
glm::dvec3 tracked_point_m(const anim::Pose& pose, double lag_s, double stroke_period_s);

// The direction of flight the chase and side cameras take their frame from:
// the beat-mean velocity's where the butterfly moves, the body's heading where
// it hovers (blended, so a slow-down does not swing the camera round).
double flight_heading_rad(const anim::Pose& pose);

// Throws InputError naming the first frame whose camera cannot be aimed: it
// sits on its target, or straight above or below it (a fixed camera the
// butterfly passes under), and the key to change. Run before any output.
// Checks every frame of the track (an export keys them all).
void check_camera_views(const CameraSettings& settings, const anim::Track& track, double period_s);

// A render's camera is aimed at its own frames and, for the motion passes,
// at the frame before or after each (neighbours -1 and +1, where the track
// has them): checks those, and names a neighbour as the frame whose motion
// needs it. `frames` lie in the track.
void check_camera_views(const CameraSettings& settings, const anim::Track& track, double period_s,
                        std::span<const std::int64_t> frames, std::span<const int> neighbours);

CameraView camera_view(const CameraSettings& settings, const anim::Pose& pose,
                       double stroke_period_s, double aspect_ratio);

// The wingspan's share of the frame width for a camera at distance_m from the
// body, as the framing defines it (the span across the view at that distance).
double span_screen_fraction(double span_m, double distance_m, double vertical_fov_rad,
                            double aspect_ratio);

}  // namespace papilio::scene
