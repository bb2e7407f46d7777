// One `--set section.key=value` assignment.
#include <string>

#include "base/input_error.h"
#include "fuzz_target.h"
#include "io/scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    papilio::io::load_scene(std::nullopt, {std::string(papilio::fuzz::as_text(data, size))});
  } catch (const papilio::InputError&) {
  }
  return 0;
}
