#include "clip/cruiser_watch.h"

#include "plan/body_position.h"

namespace papilio::clip {

CruiserWatch::CruiserWatch(const CastSetup& setup)
    : world_(setup.world), watches_(setup.members.size()) {
  if (!world_) return;
  for (std::size_t k = 0; k < setup.members.size(); ++k) {
    names_.push_back(setup.members[k].name);
    // Touching, not the planner's clearance, as for a replay (clip/flight.h).
    clearances_.push_back({world_.get(), setup.reach_m[k], 0.0});
    if (!setup.members[k].path) watches_[k].emplace(clearances_.back());
  }
}

physics::StateObserver CruiserWatch::observer(std::size_t k) {
  if (k >= watches_.size() || !watches_[k]) return {};
  plan::ContactWatch* watch = &*watches_[k];
  return [watch](double t_s, const physics::State& x) {
    watch->observe(t_s, plan::body_position_m(x));
  };
}

const std::optional<plan::SurfaceContact>& CruiserWatch::contact(std::size_t k) const {
  static const std::optional<plan::SurfaceContact> none;
  return k < watches_.size() && watches_[k] ? watches_[k]->first() : none;
}

std::string CruiserWatch::text() const {
  std::optional<std::size_t> first;
  int touching = 0;
  for (std::size_t k = 0; k < watches_.size(); ++k)
    if (contact(k)) {
      ++touching;
      if (!first || contact(k)->t_s < contact(*first)->t_s) first = k;
    }
  if (!first) return "";
  const std::string others = touching > 1 ? "; " + std::to_string(touching - 1) + " other cruiser" +
                                                (touching > 2 ? "s touch" : " touches") +
                                                " the set or the ground too"
                                          : "";
  return "'" + names_[*first] + "' cruises (no path, so nothing steers it) and " +
         plan::contact_text(*contact(*first), clearances_[*first]) + others;
}

}  // namespace papilio::clip
