#pragma once
// The reference for a guide (a DCC tool's timed keys, docs/planner.md, "A guide
// from a DCC tool"): where the guide is at each time, averaged over one wing beat, as
// the planner tracks beat means. A guide keyed from a real flight carries the
// body's in-beat swing; the average is the flight's own beat-mean path, and a
// smooth guide is hardly changed by it. Infeasible guides are InputError naming
// the time and the limit.

#include "plan/flight_limits.h"
#include "plan/path.h"
#include "plan/reference_path.h"

namespace papilio::plan {

ReferencePath build_guide_reference(const PathSpec& path, const glm::dvec3& start_m,
                                    const FlightLimits& limits);

}  // namespace papilio::plan
