#include "plan/group_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "base/input_error.h"
#include "base/stop_request.h"
#include "physics/parallel_for.h"
#include "plan/body_position.h"
#include "plan/separation.h"
#include "plan/wind_check.h"

namespace papilio::plan {
namespace {

constexpr double kSampleS = 1e-3;
constexpr double kSettleS = 0.3;  // as plan_flight flies past a path's end
// The flown centre strays from the reference by a few centimetres (the beat's
// own sway is ~3 cm each way): the first bend aims this much wider, and each
// retry adds what the last one still lacked and this again.
constexpr double kMarginM = 0.03;
constexpr int kAttempts = 6;

struct MemberWork {
  std::optional<Plan> plan;
  bool planar = false;
  physics::FlightModel flight;
  SampledFlight samples;
};

std::string metres(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v << " m";
  return s.str();
}
std::string seconds(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v << " s";
  return s.str();
}

Plan reference_for(const GroupMember& m) {
  Plan plan;
  plan.limits = flight_limits(physics::make_flight_model(m.params));
  plan.reference = build_reference(*m.path, body_position_m(m.start), plan.limits,
                                   m.params.air.gravity_m_s2);
  return plan;
}

// A planned member's schedule cut to the common end (it covers it: the planner
// flies whole beats to at least end_s).
physics::FlightModel planned_flight(const GroupMember& m, Plan& plan, double end_s) {
  plan.schedule.end_s = end_s;
  return physics::make_flight_model(m.params, plan.schedule);
}

}  // namespace

double group_end_s(const std::vector<GroupMember>& members, double fallback_s) {
  double end = -1;
  double h = 0;
  for (const GroupMember& m : members) {
    if (!m.path) continue;
    end = std::max(end, reference_for(m).reference.end_s + kSettleS);
    h = m.params.simulation.time_step_s;
  }
  if (end < 0) return fallback_s;
  return std::ceil(end / h - 1e-9) * h;
}

GroupPlan plan_group(const std::vector<GroupMember>& members, const GroupPlanOptions& options) {
  GroupPlan group;
  if (members.empty()) return group;
  const double h = members.front().params.simulation.time_step_s;
  for (const GroupMember& m : members)
    if (m.params.simulation.time_step_s != h)
      throw std::invalid_argument("plan_group: members must share one time step");
  group.end_s = group_end_s(members, members.front().params.simulation.duration_s);
  PlanOptions plan_options = options.plan;
  plan_options.end_s = group.end_s;
  const bool keep_apart = options.separation_m > 0;

  // Each on its own, in parallel.
  std::vector<MemberWork> work(members.size());
  physics::parallel_for(members.size(), options.threads, [&](std::size_t k) {
    const GroupMember& m = members[k];
    MemberWork& w = work[k];
    if (m.path) {
      w.plan = reference_for(m);
      check_wind_against_reference(m.params.air.wind, w.plan->reference, w.plan->limits,
                                   m.path->source);
      w.planar = planar_path(m.params, *m.path, m.start);
      plan_along_reference(m.params, w.planar, plan_options, m.start, *w.plan);
      w.flight = planned_flight(m, *w.plan, group.end_s);
    } else {
      physics::FlightParams p = m.params;
      p.simulation.duration_s = group.end_s;
      w.flight = physics::make_flight_model(p);
    }
    if (keep_apart) w.samples = sample_flight(w.flight, m.start, kSampleS);
  });

  if (keep_apart) {
    // Cruisers first (they cannot give way), then the planned in their order.
    std::vector<std::size_t> order(members.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_partition(order.begin(), order.end(),
                          [&](std::size_t k) { return !members[k].path; });
    const double sep = options.separation_m;
    auto message = [&](std::size_t a, std::size_t b, const CloseApproach& c,
                       const std::string& why) {
      return "'" + members[a].name + "' and '" + members[b].name + "' come within " +
             metres(c.distance_m) + " at t = " + seconds(c.t_s) + " (" + options.separation_key +
             " = " + metres(sep) + "): " + why;
    };
    std::vector<std::size_t> done;
    for (std::size_t k : order) {
      throw_if_stop_requested();
      // The earlier members this one comes too close to, the closest first.
      auto conflicts = [&](double within) {
        std::vector<std::pair<CloseApproach, std::size_t>> found;
        for (std::size_t j : done) {
          const CloseApproach c = closest_approach(work[k].samples, work[j].samples, within);
          if (c.distance_m < within) found.push_back({c, j});
        }
        std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
          return a.first.distance_m < b.first.distance_m;
        });
        return found;
      };
      auto found = conflicts(sep);
      if (!found.empty()) {
        const auto [c, j] = found.front();
        for (std::size_t j2 : done) {
          const double apart = glm::length(body_position_m(members[k].start) -
                                           body_position_m(members[j2].start));
          if (apart < sep)
            throw InputError(message(j2, k, {0.0, apart},
                                     "they start that close; place them further apart"));
        }
        if (!members[k].path)
          throw InputError(message(j, k, c,
                                   "neither flies a path the planner could bend; give one a "
                                   "path or start them further apart"));
        double keep = sep + kMarginM;
        // Those its flight passes near, on its own path or on any bend so far.
        std::vector<const SampledFlight*> near;
        for (int attempt = 0; attempt < kAttempts && !found.empty(); ++attempt) {
          Plan plan = reference_for(members[k]);
          for (std::size_t j2 : done) {
            const SampledFlight* other = &work[j2].samples;
            if (std::find(near.begin(), near.end(), other) == near.end() &&
                closest_approach(work[k].samples, *other, keep + 0.5).distance_m < keep + 0.5)
              near.push_back(other);
          }
          bend_away(plan.reference, near, keep);
          plan_along_reference(members[k].params, false, plan_options, members[k].start, plan);
          work[k].flight = planned_flight(members[k], plan, group.end_s);
          work[k].plan = std::move(plan);
          work[k].samples = sample_flight(work[k].flight, members[k].start, kSampleS);
          found = conflicts(sep);
          if (!found.empty()) keep += sep - found.front().first.distance_m + kMarginM;
        }
        if (!found.empty())
          throw InputError(message(found.front().second, k, found.front().first,
                                   "the planner could not bend '" + members[k].name +
                                       "' round it; space their paths further apart"));
        ++group.bent;
      }
      done.push_back(k);
    }
    group.closest_m = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < members.size(); ++a)
      for (std::size_t b = a + 1; b < members.size(); ++b)
        group.closest_m = std::min(
            group.closest_m,
            closest_approach(work[a].samples, work[b].samples, sep + 1.0).distance_m);
  } else {
    group.closest_m = std::numeric_limits<double>::quiet_NaN();
  }
  for (MemberWork& w : work) group.flights.push_back(std::move(w.flight));
  return group;
}

}  // namespace papilio::plan
