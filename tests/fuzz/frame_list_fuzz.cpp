// A `--frames` list, checked against the default clip's 1201 frames.
#include "base/input_error.h"
#include "clip/frame_range.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto frames = papilio::clip::frames_in_clip(
        papilio::clip::parse_frame_list(papilio::fuzz::as_text(data, size)), 0, 1201);
    for (std::size_t i = 1; i < frames.size(); ++i)
      if (frames[i] <= frames[i - 1]) __builtin_trap();  // ascending, each once
  } catch (const papilio::InputError&) {
  }
  return 0;
}
