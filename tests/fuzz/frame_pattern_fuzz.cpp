// An output pattern (`--output`), and the paths it gives.
#include <string>

#include "base/input_error.h"
#include "fuzz_target.h"
#include "io/frames/frame_pattern.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const papilio::io::FramePattern pattern{std::string(papilio::fuzz::as_text(data, size))};
    for (const std::int64_t frame :
         {std::int64_t{0}, std::int64_t{7}, std::int64_t{-3}, INT64_MIN, INT64_MAX})
      (void)pattern.path_for(frame);
    (void)pattern.folder();
    pattern.check_frame_count(2);
  } catch (const papilio::InputError&) {
  }
  return 0;
}
