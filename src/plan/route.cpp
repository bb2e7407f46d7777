#include "plan/route.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <unordered_map>

#include "base/input_error.h"
#include "base/number_text.h"
#include "base/stop_request.h"
#include "plan/number_text.h"
#include "plan/plan_report.h"
#include "plan/smooth_curve.h"

namespace papilio::plan {
namespace {

constexpr int kSamplesPerLeg = 100;  // as the reference curve samples a leg
constexpr double kCellM = 0.04;      // the search grid: a 30 cm gap leaves cells to pass
constexpr double kSearchPadM = 2.0;  // how far round a leg's ends the search may go
constexpr std::size_t kMaxCells = 4'000'000;
constexpr int kMaxRefinements = 8;

// Within this of a leg's ends the margin eases to nothing: a waypoint may
// lie anywhere the clearance allows, nearer than the margin.
constexpr double kEndRampM = 0.3;

// Free space for the butterfly's centre on one leg: at least base_m (reach +
// clearance) from every surface, and extra_m more away from the leg's ends.
struct FreeSpace {
  const Clearance& clear;
  double base_m, extra_m;
  glm::dvec3 a{0.0}, b{0.0};  // the leg's ends

  double keep(const glm::dvec3& p) const {
    const double d = std::min(glm::length(p - a), glm::length(p - b));
    return base_m + extra_m * std::clamp(d / kEndRampM, 0.0, 1.0);
  }
  double gap(const glm::dvec3& p) const {
    const double k = keep(p);
    const world::NearestSurface n = clear.world->nearest(p, k + 1.0);
    return (n.name.empty() ? k + 1.0 : n.distance_m) - k;
  }
  // Marches a to b by the free distance (sphere tracing): the gap changes no
  // faster than (1 + extra_m / kEndRampM) times the point moves, so no
  // surface is skipped. From a free point, so a closed mesh is entered only
  // through its surface.
  bool segment_free(const glm::dvec3& from, const glm::dvec3& to) const {
    const double length = glm::length(to - from);
    const double rate = 1.0 + extra_m / kEndRampM;
    double s = 0;
    while (true) {
      const glm::dvec3 p = length > 0 ? from + (to - from) * (s / length) : from;
      const double g = gap(p);
      if (g < 0) return false;
      if (s >= length) return true;
      s = std::min(length, s + std::max(g / rate, 0.005));
    }
  }
  // The first point of p[from..to] that is not free; to + 1 when all are.
  std::size_t first_blocked(const std::vector<glm::dvec3>& p, std::size_t from,
                            std::size_t to) const {
    for (std::size_t i = from; i < to; ++i)
      if (!segment_free(p[i], p[i + 1])) return gap(p[i]) < 0 ? i : i + 1;
    return to + 1;
  }
};

double polyline_length(const std::vector<glm::dvec3>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += glm::length(p[i] - p[i - 1]);
  return s;
}

std::vector<glm::dvec3> points_of(const PathSpec& path, const glm::dvec3& start) {
  std::vector<glm::dvec3> pts{start};
  for (const Waypoint& w : path.waypoints) pts.push_back(w.position_m);
  return pts;
}

std::string leg_name(const PathSpec& path, std::size_t leg) {
  const int from = leg == 0 ? 0 : user_waypoint_number(path.waypoints, leg - 1);
  return path.source + " leg from " +
         (from == 0 ? std::string("the start") : "waypoint " + std::to_string(from)) +
         " to waypoint " + std::to_string(from + 1);
}

// A* over cells of kCellM from a to b, 26-connected, each cell's gap asked
// once. A cell within a cell of the keep costs up to 3 times as much to
// cross, so the route keeps room where there is room, and still threads a
// gap where there is not. The cells' centres from a to b; empty when none is
// found within the search box, with `exhausted` set when it stopped at
// kMaxCells.
std::vector<glm::dvec3> search(const FreeSpace& space, const glm::dvec3& a, const glm::dvec3& b,
                               bool& exhausted) {
  exhausted = false;
  const glm::dvec3 lo = glm::min(a, b) - kSearchPadM, hi = glm::max(a, b) + kSearchPadM;
  const glm::ivec3 lo_cell(glm::floor((lo - a) / kCellM)), hi_cell(glm::ceil((hi - a) / kCellM));
  const glm::ivec3 goal(glm::round((b - a) / kCellM));
  auto key = [](const glm::ivec3& c) {
    auto part = [](int v) { return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1FFFFF; };
    return part(c.x) << 42 | part(c.y) << 21 | part(c.z);
  };
  auto centre = [&](const glm::ivec3& c) { return a + glm::dvec3(c) * kCellM; };
  std::unordered_map<std::uint64_t, float> gap_of;
  auto cell_gap = [&](const glm::ivec3& c) -> double {
    if (c == glm::ivec3(0) || c == goal) return kCellM;
    const auto [it, added] = gap_of.try_emplace(key(c), 0.0f);
    if (added) it->second = static_cast<float>(space.gap(centre(c)));
    return it->second;
  };
  struct Node {
    double f;
    glm::ivec3 cell;
    bool operator>(const Node& o) const { return f > o.f; }
  };
  std::priority_queue<Node, std::vector<Node>, std::greater<Node>> open;
  std::unordered_map<std::uint64_t, std::pair<double, glm::ivec3>> best;  // cost, parent
  const auto h = [&](const glm::ivec3& c) { return glm::length(glm::dvec3(goal - c)) * kCellM; };
  best[key(glm::ivec3(0))] = {0.0, glm::ivec3(0)};
  open.push({h(glm::ivec3(0)), glm::ivec3(0)});
  std::size_t popped = 0;
  while (!open.empty()) {
    const Node n = open.top();
    open.pop();
    if ((++popped & 0xFFF) == 0) throw_if_stop_requested();
    if (gap_of.size() > kMaxCells) {
      exhausted = true;
      break;
    }
    const double g = best[key(n.cell)].first;
    if (n.f > g + h(n.cell) + 1e-9) continue;  // a better way here was found since
    if (n.cell == goal) {
      std::vector<glm::dvec3> cells;
      for (glm::ivec3 c = goal; c != glm::ivec3(0); c = best[key(c)].second)
        cells.push_back(centre(c));
      cells.push_back(a);
      std::reverse(cells.begin(), cells.end());
      cells.back() = b;
      return cells;
    }
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (!dx && !dy && !dz) continue;
          const glm::ivec3 m = n.cell + glm::ivec3(dx, dy, dz);
          if (glm::any(glm::lessThan(m, lo_cell)) || glm::any(glm::greaterThan(m, hi_cell)))
            continue;
          const double free_m = cell_gap(m);
          if (free_m < 0) continue;
          const double crowding = std::max(0.0, (kCellM - free_m) / kCellM);
          const double cost =
              g + glm::length(glm::dvec3(dx, dy, dz)) * kCellM * (1.0 + 2.0 * crowding);
          const auto it = best.find(key(m));
          if (it != best.end() && it->second.first <= cost) continue;
          best[key(m)] = {cost, n.cell};
          open.push({cost + h(m), m});
        }
  }
  return {};
}

// The found cells shortened to their corners by line of sight: from each
// corner, on to the last cell still in free sight of it.
std::vector<glm::dvec3> corners(const FreeSpace& space, const std::vector<glm::dvec3>& cells) {
  std::vector<glm::dvec3> out;
  std::size_t i = 0;
  while (i + 1 < cells.size()) {
    std::size_t j = i + 1;
    while (j + 1 < cells.size() && space.segment_free(cells[i], cells[j + 1])) ++j;
    if (j + 1 < cells.size()) out.push_back(cells[j]);
    i = j;
  }
  return out;
}

Waypoint routed_at(const glm::dvec3& p) {
  Waypoint w;
  w.position_m = p;
  w.routed = true;
  return w;
}

}  // namespace

RoutedPath route_path(const PathSpec& path, const glm::dvec3& start, const Clearance& clear,
                      double margin_m) {
  RoutedPath r;
  r.path = path;
  const std::vector<glm::dvec3> straight =
      sample_smooth_curve(points_of(path, start), kSamplesPerLeg);
  r.straight_length_m = polyline_length(straight);
  r.route_length_m = r.straight_length_m;
  if (!clear.world || !path.guide.empty() || path.waypoints.empty()) return r;
  const double base_m = clear.reach_m + clear.clearance_m;
  // The leg from a to b: the margin kept on its curve; the search and its
  // corners keep a cell more where they can, so the curve has room to round them.
  auto leg_space = [&](const glm::dvec3& a, const glm::dvec3& b, double extra_m) {
    FreeSpace f{clear, base_m, extra_m};
    f.a = a;
    f.b = b;
    return f;
  };
  std::vector<bool> searched(path.waypoints.size(), false);  // leg k ends at waypoint k
  for (int round = 0; round <= kMaxRefinements; ++round) {
    const std::vector<glm::dvec3> pts = points_of(r.path, start);
    const std::vector<glm::dvec3> curve = sample_smooth_curve(pts, kSamplesPerLeg);
    std::vector<std::pair<std::size_t, glm::dvec3>> blocked;  // leg, where
    for (std::size_t leg = 0; leg + 1 < pts.size(); ++leg) {
      const std::size_t from = leg * kSamplesPerLeg, to = from + kSamplesPerLeg;
      const std::size_t at =
          leg_space(pts[leg], pts[leg + 1], margin_m).first_blocked(curve, from, to);
      if (at <= to) blocked.push_back({leg, curve[at]});
    }
    if (blocked.empty()) {
      r.route_length_m = polyline_length(curve);
      return r;
    }
    auto blocker = [&](const glm::dvec3& p) {
      const world::NearestSurface n = clear.world->nearest(p);
      return (n.name == "ground" ? std::string("the ground") : "'" + n.name + "'") + " near " +
             vector_text(n.point_m) + " m";
    };
    if (round == kMaxRefinements)
      throw InputError(leg_name(r.path, blocked.front().first) +
                       ": no smooth route clear of the set was found (the curve through the "
                       "routed points still passes too near " +
                       blocker(blocked.front().second) + "); move or add waypoints");
    // From the last, so earlier legs keep their indices.
    for (auto it = blocked.rbegin(); it != blocked.rend(); ++it) {
      const std::size_t leg = it->first;
      const glm::dvec3 a = pts[leg], b = pts[leg + 1];
      std::vector<glm::dvec3> inserted;
      if (!searched[leg]) {
        searched[leg] = true;
        bool exhausted = false;
        const std::vector<glm::dvec3> cells = search(leg_space(a, b, margin_m), a, b, exhausted);
        if (cells.empty())
          throw InputError(leg_name(r.path, leg) +
                           (exhausted ? ": the search round the set gave up after " +
                                            message_number(kMaxCells) + " cells"
                                      : ": no route clear of the set within " +
                                            number(kSearchPadM) + " m of it") +
                           "; it is blocked by " + blocker(it->second));
        inserted = corners(leg_space(a, b, margin_m + kCellM), cells);
        ++r.legs_routed;
      }
      // A leg whose straight line is clear but whose curve is not: pull the
      // curve to the line with a point at its middle.
      if (inserted.empty()) inserted.push_back(0.5 * (a + b));
      if (r.path.waypoints.size() + inserted.size() > kMaxWaypoints)
        throw InputError(leg_name(r.path, leg) + ": the route round the set needs more than " +
                         std::to_string(kMaxWaypoints) + " points; simplify the path");
      std::vector<Waypoint> points;
      for (const glm::dvec3& p : inserted) points.push_back(routed_at(p));
      r.path.waypoints.insert(r.path.waypoints.begin() + static_cast<std::ptrdiff_t>(leg),
                              points.begin(), points.end());
      searched.insert(searched.begin() + static_cast<std::ptrdiff_t>(leg), points.size(), true);
    }
  }
  return r;
}

RoutedPlan plan_clear_of_world(const physics::FlightParams& params, const PathSpec& path,
                               const Clearance& clear, const PlanOptions& options) {
  RoutedPlan r;
  bool first = true;
  for (const double margin_m : {0.03, 0.06, 0.12}) {
    RoutedPlan next;
    try {
      next.route = route_path(path, glm::dvec3(0.0), clear, margin_m);
      next.plan = plan_flight(params, next.route.path, options);
    } catch (const InputError&) {
      // A wider margin that closes a gap the first one passed: the first
      // one's flight, and its contact, are the answer.
      if (first) throw;
      break;
    }
    // One replay measures the plan and watches every step.
    ContactWatch watch(clear);
    next.report = evaluate_plan(physics::make_flight_model(params, next.plan.schedule),
                                next.route.path, next.plan.reference, {}, &watch);
    next.contact = watch.first();
    r = std::move(next);
    first = false;
    if (!r.contact || !path.guide.empty()) break;
  }
  return r;
}

}  // namespace papilio::plan
