#include "plan/group_planner.h"

#include <algorithm>
#include <atomic>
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
// A bend aims this much wider than the separation: the flight follows a bend
// to within a centimetre or two, and a retry bends again by what is left.
constexpr double kMarginM = 0.02;
constexpr int kAttempts = 6;
constexpr double kMaxSamples = 5e7;  // 24 bytes each

struct MemberWork {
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

FlightLimits limits_of(const GroupMember& m) {
  return m.limits ? *m.limits : flight_limits(physics::make_flight_model(m.params));
}

Plan reference_for(const GroupMember& m, const FlightLimits& limits) {
  Plan plan;
  plan.limits = limits;
  plan.reference =
      build_reference(*m.path, body_position_m(m.start), plan.limits, m.params.air.gravity_m_s2);
  return plan;
}

// A planned member's schedule cut to the common end (it covers it: the planner
// flies whole beats to at least end_s).
physics::FlightModel planned_flight(const GroupMember& m, Plan& plan, double end_s) {
  plan.schedule.end_s = end_s;
  return physics::make_flight_model(m.params, plan.schedule);
}

// A sampled flight as evaluate_flown reads it: sample k at the time the
// integrator gave it, step k * stride.
FlownPositions flown_positions(const SampledFlight& f, double time_step_s) {
  const std::int64_t stride = std::llround(f.dt_s / time_step_s);
  FlownPositions flown;
  flown.body_m = f.position_m;
  flown.t_s.resize(f.position_m.size());
  for (std::size_t k = 0; k < flown.t_s.size(); ++k)
    flown.t_s[k] = static_cast<double>(static_cast<std::int64_t>(k) * stride) * time_step_s;
  return flown;
}

}  // namespace

namespace {

double end_of(const std::vector<GroupMember>& members, const std::vector<FlightLimits>& limits,
              double fallback_s) {
  double end = -1;
  double h = 0;
  std::vector<int> clocks_done;
  for (std::size_t k = 0; k < members.size(); ++k) {
    if (!members[k].path) continue;
    const int clock = members[k].clock;
    if (clock >= 0) {
      if (std::find(clocks_done.begin(), clocks_done.end(), clock) != clocks_done.end()) continue;
      clocks_done.push_back(clock);
    }
    throw_if_stop_requested();
    end = std::max(end, reference_for(members[k], limits[k]).reference.end_s + kSettleS);
    h = members[k].params.simulation.time_step_s;
  }
  if (end < 0) return fallback_s;
  return std::ceil(end / h - 1e-9) * h;
}

// Each member's limits (those with a path), on all cores.
std::vector<FlightLimits> all_limits(const std::vector<GroupMember>& members, unsigned threads) {
  std::vector<FlightLimits> limits(members.size());
  physics::parallel_for(members.size(), threads, [&](std::size_t k) {
    throw_if_stop_requested();  // ~20 ms each
    if (members[k].path) limits[k] = limits_of(members[k]);
  });
  return limits;
}

}  // namespace

double group_end_s(const std::vector<GroupMember>& members, double fallback_s) {
  return end_of(members, all_limits(members, 0), fallback_s);
}

void check_group_size(std::size_t count, double end_s, double time_step_s,
                      const GroupPlanOptions& options) {
  if (options.separation_m <= 0) return;
  // Every member's flight is held sampled while the group is kept apart.
  const double every_s = std::max(1.0, std::round(kSampleS / time_step_s)) * time_step_s;
  const double samples = static_cast<double>(count) * (end_s / every_s + 1);
  if (samples > kMaxSamples) {
    std::ostringstream m;
    m << count << " butterflies flying " << end_s << " s, kept apart (" << options.separation_m
      << " m), hold " << samples
      << " samples of 1 ms; at most 5e7 (about 1.2 GB): lower the count, shorten the path, "
      << "or set " << options.separation_key << " = 0";
    throw InputError(m.str());
  }
}

GroupPlan plan_group(const std::vector<GroupMember>& members, const GroupPlanOptions& options) {
  GroupPlan group;
  if (members.empty()) return group;
  const double h = members.front().params.simulation.time_step_s;
  for (const GroupMember& m : members)
    if (m.params.simulation.time_step_s != h)
      throw std::invalid_argument("plan_group: members must share one time step");
  const bool keep_apart = options.separation_m > 0;
  const std::vector<FlightLimits> limits = all_limits(members, options.threads);
  group.end_s = end_of(members, limits, members.front().params.simulation.duration_s);
  check_group_size(members.size(), group.end_s, h, options);
  PlanOptions plan_options = options.plan;
  plan_options.end_s = group.end_s;
  plan_options.progress = {};  // members plan in parallel: the group reports them
  std::atomic<std::int64_t> planned{0};
  group.reports.resize(members.size());
  group.contacts.resize(members.size());
  // A watch for member k when it has a path and a world; it rides along the
  // runs the group makes anyway, or a run of its own.
  auto watch_for = [&](std::size_t k) -> std::optional<ContactWatch> {
    if (!members[k].path || k >= options.clearances.size() || !options.clearances[k].world)
      return std::nullopt;
    return ContactWatch(options.clearances[k]);
  };

  // Each on its own, in parallel.
  std::vector<MemberWork> work(members.size());
  physics::parallel_for(members.size(), options.threads, [&](std::size_t k) {
    const GroupMember& m = members[k];
    MemberWork& w = work[k];
    if (m.path) {
      Plan plan = reference_for(m, limits[k]);
      check_wind_against_reference(m.params.air.wind, plan.reference, plan.limits, m.path->source);
      plan_along_reference(m.params, planar_path(m.params, *m.path, m.start), plan_options, m.start,
                           plan);
      w.flight = planned_flight(m, plan, group.end_s);
      std::optional<ContactWatch> watch = watch_for(k);
      ContactWatch* watching = watch ? &*watch : nullptr;
      if (keep_apart) w.samples = sample_flight(w.flight, m.start, kSampleS, watching);
      // Kept apart, its samples are the flight already flown.
      if (options.report)
        group.reports[k] =
            keep_apart
                ? evaluate_flown(w.flight, flown_positions(w.samples, h), *m.path, plan.reference)
                : evaluate_plan(w.flight, *m.path, plan.reference, m.start, watching);
      else if (!keep_apart && watch)
        physics::run_flight(
            w.flight,
            [&](std::int64_t, double t, const physics::State& x) {
              watch->observe(t, body_position_m(x));
            },
            m.start);
      if (watch) group.contacts[k] = watch->first();
    } else {
      physics::FlightParams p = m.params;
      p.simulation.duration_s = group.end_s;
      w.flight = physics::make_flight_model(p);
      if (keep_apart) w.samples = sample_flight(w.flight, m.start, kSampleS);
    }
    if (options.progress) options.progress(++planned, static_cast<std::int64_t>(members.size()));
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
          const double apart =
              glm::length(body_position_m(members[k].start) - body_position_m(members[j2].start));
          if (apart < sep)
            throw InputError(
                message(j2, k, {0.0, apart}, "they start that close; place them further apart"));
        }
        if (!members[k].path)
          throw InputError(message(j, k, c,
                                   "neither flies a path the planner could bend; give one a "
                                   "path or start them further apart"));
        const double keep = sep + kMarginM;
        // Those its flight passes near, on its own path or on any bend so far.
        std::vector<const SampledFlight*> near;
        Plan plan = reference_for(members[k], limits[k]);
        // Bent where it flies on past its own path too.
        if (group.end_s > plan.reference.end_s + kSettleS)
          extend_reference(plan.reference,
                           group.end_s + 3.0 / members[k].params.stroke.frequency_hz);
        for (int attempt = 0; attempt < kAttempts && !found.empty(); ++attempt) {
          for (std::size_t j2 : done) {
            const SampledFlight* other = &work[j2].samples;
            if (std::find(near.begin(), near.end(), other) == near.end() &&
                closest_approach(work[k].samples, *other, keep + 0.5).distance_m < keep + 0.5)
              near.push_back(other);
          }
          // Each bend adds to the last, measured on the flight it gave.
          bend_away(plan.reference, work[k].samples, near, keep);
          check_wind_against_reference(members[k].params.air.wind, plan.reference, plan.limits,
                                       members[k].path->source);
          plan_along_reference(members[k].params, false, plan_options, members[k].start, plan);
          work[k].flight = planned_flight(members[k], plan, group.end_s);
          std::optional<ContactWatch> watch = watch_for(k);
          work[k].samples =
              sample_flight(work[k].flight, members[k].start, kSampleS, watch ? &*watch : nullptr);
          if (watch) group.contacts[k] = watch->first();
          found = conflicts(sep);
        }
        if (!found.empty())
          throw InputError(message(found.front().second, k, found.front().first,
                                   "the planner could not bend '" + members[k].name +
                                       "' round it; space their paths further apart"));
        ++group.bent;
        group.reports[k].reset();
      }
      done.push_back(k);
    }
    // The closest pair, each pair compared only where it beats the closest so far.
    group.closest_m = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < members.size(); ++a) {
      throw_if_stop_requested();
      for (std::size_t b = a + 1; b < members.size(); ++b)
        group.closest_m = std::min(
            group.closest_m,
            closest_approach(work[a].samples, work[b].samples, std::min(sep + 1.0, group.closest_m))
                .distance_m);
    }
  } else {
    group.closest_m = std::numeric_limits<double>::quiet_NaN();
  }
  for (MemberWork& w : work) group.flights.push_back(std::move(w.flight));
  return group;
}

}  // namespace papilio::plan
