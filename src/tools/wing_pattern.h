#pragma once
// The swallowtail wing (Papilio xuthus, upperside) as 2-D geometry in wing
// units: x = span / L outward from the hinge (0..1, the forewing apex at 1),
// z = forward / L (the leading edge is at +z, the tail at -z). Both the
// texture painter and the wing mesh use it, so the alpha outline and the
// geometry agree.

#include <vector>

#include <glm/glm.hpp>

namespace papilio::tools {

using Polyline = std::vector<glm::dvec2>;

// The texture covers x in [0, 1] and z in [kWingZBottom, kWingZTop].
inline constexpr double kWingZTop = 0.22;
inline constexpr double kWingZBottom = -0.80;

struct WingPattern {
  Polyline fore_costa;   // leading edge, base -> apex
  Polyline fore_termen;  // outer margin, apex -> tornus
  Polyline fore_inner;   // inner margin, tornus -> base
  Polyline hind_front;   // base -> outer angle (mostly under the forewing)
  Polyline hind_termen;  // outer margin, outer angle -> tail base (scalloped by `scallops`)
  Polyline hind_tail;    // tail, front base -> tip -> back base
  Polyline hind_inner;   // anal angle -> base along the abdomen
  std::vector<Polyline> fore_veins;
  std::vector<Polyline> hind_veins;
  std::vector<glm::dvec3> scallops;           // (x, z, radius) bites out of the hind margin
  std::vector<glm::dvec2> fore_margin_spots;  // pale yellow spots in the black margin
  std::vector<glm::dvec2> hind_lunules;       // pale yellow crescents at the hind margin
  std::vector<glm::dvec2> hind_blue_spots;    // blue spots inside the hind black band
  glm::dvec2 eyespot{0.0};                    // orange eyespot at the anal angle

  Polyline fore_outline() const;  // closed polygon
  Polyline hind_outline() const;  // closed polygon, tail included, before scallops
};

const WingPattern& wing_pattern();

bool inside_polygon(const Polyline& polygon, glm::dvec2 p);
double distance_to_polyline(const Polyline& line, glm::dvec2 p);

// Point on the wing (forewing or hind wing, scallops removed).
bool inside_wing(glm::dvec2 p);

}  // namespace papilio::tools
