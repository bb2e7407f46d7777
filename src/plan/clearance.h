#pragma once
// Keeping the butterfly clear of the world (docs/set.md): its extent against
// the set and the ground, on every RK4 step of a flight, and a path's
// waypoints and guide keys before it is planned.
//
// The extent: the body and the disc the wings sweep about its long axis, of
// radius hinge offset + L (MODEL.md's wing length). It is held here as the
// ball round the body centre that holds both (`reach_m`): a superset, exact
// sideways and below for a level body, up to the disc's radius wide along
// the body axis.

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "physics/flight.h"
#include "plan/path.h"
#include "world/solid_world.h"

namespace papilio::plan {

struct Clearance {
  const world::SolidWorld* world = nullptr;
  double reach_m = 0;      // the extent's ball
  double clearance_m = 0;  // kept between it and any surface
};

struct SurfaceContact {
  double t_s = 0;
  glm::dvec3 body_m{0.0};   // the body centre then
  glm::dvec3 point_m{0.0};  // the surface point nearest it
  std::string surface;      // a set node's name, or "ground"
  double gap_m = 0;         // extent to surface (negative: into it)
};

// The first RK4 step (from `start`, the initial state included) at which the
// extent comes nearer than the clearance to a surface; none when it never
// does. The distance to the world changes no faster than the body moves, so
// a step within the last query's free margin of its point needs no query:
// every step is checked, few are asked.
class ContactWatch {
 public:
  explicit ContactWatch(const Clearance& c) : c_(c) {}
  void observe(double t_s, const glm::dvec3& body_m);
  const std::optional<SurfaceContact>& first() const { return first_; }

 private:
  Clearance c_;
  glm::dvec3 asked_at_{0.0};
  double free_m_ = -1;  // how far the body may move from asked_at_ and stay clear
  std::optional<SurfaceContact> first_;
};

std::optional<SurfaceContact> first_contact(const physics::FlightModel& flight,
                                            const physics::State& start, const Clearance& c);

// InputError for the first waypoint (or guide key) inside the set, below the
// ground, or whose extent would come nearer than the clearance to a surface,
// naming it, the surface and the nearest free point.
void check_path_clear(const PathSpec& path, const Clearance& c);

// The same for one point, `what` naming it ("the start").
void check_point_clear(const glm::dvec3& p, const std::string& what, const Clearance& c);

// "comes within 0.4 cm of 'wall' at t = 1.23 s (body at [...] m)": for messages.
std::string contact_text(const SurfaceContact& contact, const Clearance& c);

}  // namespace papilio::plan
