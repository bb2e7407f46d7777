// A scene file's text, as `--scene F` reads it.
#include "base/input_error.h"
#include "fuzz_target.h"
#include "io/scene/scene_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    papilio::io::parse_scene(papilio::fuzz::as_text(data, size), "fuzz.toml");
  } catch (const papilio::InputError&) {
  }
  return 0;
}
