// A guide CSV's text, as [path] file = "guide.csv" reads it, and the reference
// the planner builds from its keys.
#include "base/input_error.h"
#include "fuzz_target.h"
#include "io/guide/guide_file.h"
#include "physics/params.h"
#include "plan/guide_reference.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const papilio::plan::FlightLimits limits = papilio::plan::flight_limits(
      papilio::physics::make_flight_model(papilio::physics::paper_defaults()));
  try {
    papilio::plan::PathSpec path;
    path.guide = papilio::io::parse_guide_csv(papilio::fuzz::as_text(data, size), "fuzz.csv");
    // The reference is sampled every 5 ms: keep a run short (a guide may last an hour).
    if (!path.guide.empty() && path.guide.back().t_s < 30)
      papilio::plan::build_guide_reference(path, glm::dvec3(0.0), limits);
  } catch (const papilio::InputError&) {
  }
  return 0;
}
