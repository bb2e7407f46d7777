// A control schedule's text, as --controls reads it.
#include "base/input_error.h"
#include "fuzz_target.h"
#include "io/controls/control_file.h"
#include "physics/params.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const papilio::physics::FlightParams params = papilio::physics::paper_defaults();
  try {
    papilio::io::parse_control_schedule(papilio::fuzz::as_text(data, size), "fuzz.csv",
                                        params.stroke, params.simulation);
  } catch (const papilio::InputError&) {
  }
  return 0;
}
