#include "plan/clearance.h"

#include <algorithm>
#include <cmath>

#include "base/input_error.h"
#include "physics/simulation.h"
#include "plan/body_position.h"
#include "plan/number_text.h"

namespace papilio::plan {
namespace {

// A query looks this far past the clearance: far from everything, the body
// flies half a metre between queries.
constexpr double kLookAheadM = 0.5;

std::string cm(double m) { return number(m * 100) + " cm"; }

// A point the extent keeps the clearance from `surface` at, seen from p: out
// along the line from the surface point through p (or up, from the ground).
glm::dvec3 nearest_free_point(const glm::dvec3& p, const world::NearestSurface& n, bool inside,
                              const Clearance& c) {
  const double keep = c.reach_m + c.clearance_m + 1e-3;
  if (n.name == "ground" || n.name.empty()) return {p.x, c.world->ground_height_m() + keep, p.z};
  glm::dvec3 out = p - n.point_m;
  if (inside) out = -out;
  const double len = glm::length(out);
  if (!(len > 1e-9)) out = {0, 1, 0};
  return n.point_m + out / std::max(len, 1e-9) * keep;
}

}  // namespace

void check_point_clear(const glm::dvec3& p, const std::string& what, const Clearance& c) {
  const world::SolidWorld& w = *c.world;
  const std::string inside = w.inside_of(p);
  const world::NearestSurface n = w.nearest(p);
  const std::string rule = "; the butterfly reaches " + cm(c.reach_m) +
                           " from its centre and keeps path.clearance_m = " + cm(c.clearance_m) +
                           " from every surface";
  // A suggestion only where it is free itself: the nearest surface of a point
  // inside one node may be another's.
  auto suggestion = [&](const glm::dvec3& q) {
    const bool free =
        w.inside_of(q).empty() && w.nearest(q).distance_m >= c.reach_m + c.clearance_m;
    return free ? "; the nearest free point is " + vector_text(q) + " m"
                : std::string("; no free point was found next to it");
  };
  if (!inside.empty())
    throw InputError(what + " at " + vector_text(p) + " m is " +
                     (inside == "ground" ? std::string("below the ground")
                                         : "inside '" + inside + "' (the set)") +
                     suggestion(nearest_free_point(
                         p, inside == "ground" ? world::NearestSurface{} : n, true, c)) +
                     rule);
  if (n.distance_m < c.reach_m + c.clearance_m)
    throw InputError(what + " at " + vector_text(p) + " m is " + cm(n.distance_m) + " from " +
                     (n.name == "ground" ? std::string("the ground") : "'" + n.name + "'") +
                     suggestion(nearest_free_point(p, n, false, c)) + rule);
}

void ContactWatch::observe(double t_s, const glm::dvec3& body_m) {
  if (first_) return;
  if (free_m_ >= 0 && glm::length(body_m - asked_at_) < free_m_) return;
  const double keep = c_.reach_m + c_.clearance_m;
  const world::NearestSurface n = c_.world->nearest(body_m, keep + kLookAheadM);
  asked_at_ = body_m;
  const double gap = n.name.empty() ? keep + kLookAheadM : n.distance_m;
  // Deep inside a closed mesh the nearest surface may be far: asked once, at
  // the first step; after it, a body clear of every surface moves into one
  // only through its surface, which the distance sees.
  const std::string inside = free_m_ < 0 ? c_.world->inside_of(body_m) : "";
  if (gap < keep || !inside.empty()) {
    first_ = SurfaceContact{t_s, body_m, n.point_m, inside.empty() ? n.name : inside,
                            inside.empty() ? gap - c_.reach_m : -(gap + c_.reach_m)};
    return;
  }
  free_m_ = gap - keep;
}

std::optional<SurfaceContact> first_contact(const physics::FlightModel& flight,
                                            const physics::State& start, const Clearance& c) {
  ContactWatch watch(c);
  physics::run_flight(
      flight,
      [&](std::int64_t, double t, const physics::State& x) {
        watch.observe(t, body_position_m(x));
      },
      start);
  return watch.first();
}

void check_path_clear(const PathSpec& path, const Clearance& c) {
  for (std::size_t k = 0; k < path.waypoints.size(); ++k)
    check_point_clear(path.waypoints[k].position_m,
                      path.source + " waypoint " + std::to_string(k + 1), c);
  for (const GuideKey& key : path.guide)
    check_point_clear(key.position_m, path.source + ": the guide at t = " + number(key.t_s) + " s",
                      c);
}

std::string contact_text(const SurfaceContact& contact, const Clearance& c) {
  const std::string surface =
      contact.surface == "ground" ? std::string("the ground") : "'" + contact.surface + "'";
  return (contact.gap_m < 0 ? "meets " + surface
                            : "comes within " + cm(contact.gap_m) + " of " + surface) +
         " at t = " + number(contact.t_s) + " s (body centre at " + vector_text(contact.body_m) +
         " m, surface at " + vector_text(contact.point_m) + " m; it reaches " + cm(c.reach_m) +
         " from its centre" +
         (c.clearance_m > 0 ? ", path.clearance_m = " + cm(c.clearance_m) : std::string()) + ")";
}

}  // namespace papilio::plan
