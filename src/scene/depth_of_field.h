#pragma once
// Depth of field by accumulation: the frame is drawn from points spread over
// a thin lens's aperture and averaged (with the motion blur's sub-frames when
// both are on). Each view is sheared so the focus plane projects where the
// centre view puts it: what lies at the focus distance stays sharp, nearer and
// farther blurs by the lens's circle of confusion.

#include <vector>

#include <glm/glm.hpp>

#include "scene/draw_list.h"

namespace papilio::scene {

struct Lens {
  double f_stop = 0;             // 0: a pinhole (no depth of field)
  double sensor_height_mm = 24;  // full frame; with the field of view, the focal length
};

// The aperture's radius in metres for a view of this vertical field of view:
// focal length (sensor height / 2) / tan(fov / 2), over twice the f-number.
double aperture_radius_m(const Lens& lens, double vertical_fov_rad);

// `count` views across the aperture (a Vogel spiral: even cover, no clumps),
// focused at `focus_m` (a world point on the focus plane).
std::vector<CameraView> aperture_views(const CameraView& centre, const glm::dvec3& focus_m,
                                       double aperture_radius_m, int count);

}  // namespace papilio::scene
