#pragma once
// Cruisers among the cast (docs/set.md#cruisers): members with no path fly
// trimmed, unsteered, the model's flight for their parameters, as the
// paper's own flight is. Like a replay, one that meets the set or the ground
// is reported, not refused: a watch rides along each one's run, one the
// command makes anyway (the bake's, simulate's), so it costs no flight.

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clip/cast.h"
#include "physics/simulation.h"
#include "plan/clearance.h"
#include "world/solid_world.h"

namespace papilio::clip {

class CruiserWatch {
 public:
  // Every member of `setup` with no path, watched for touching the world
  // (kept alive here: `setup` may be a temporary).
  explicit CruiserWatch(const CastSetup& setup);

  // What rides along member k's run; empty when k is not watched. Calls for
  // different k may come from different threads.
  physics::StateObserver observer(std::size_t k);

  // Member k's first touch, once its run is done; none for a member on a path.
  const std::optional<plan::SurfaceContact>& contact(std::size_t k) const;

  // The earliest touch among them, said for a warning, and how many others
  // touch; empty when none does.
  std::string text() const;

 private:
  std::shared_ptr<const world::SolidWorld> world_;  // held: the watches point into it
  std::vector<std::string> names_;
  std::vector<plan::Clearance> clearances_;
  std::vector<std::optional<plan::ContactWatch>> watches_;
};

}  // namespace papilio::clip
