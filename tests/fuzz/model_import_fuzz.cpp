// A model file (glTF binary, through assimp), as `[model] file` loads it,
// and the node binding that follows.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/input_error.h"
#include "fuzz_target.h"
#include "io/model/model_binding.h"
#include "io/model/model_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("papilio_fuzz_model_" + std::to_string(::getpid()) + ".glb");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const papilio::scene::Model model = papilio::io::load_model(file);
    papilio::io::bind_model_nodes(model, "body", "wing_left", "wing_right", file.string());
  } catch (const papilio::InputError&) {
  }
  // Each input's file goes when it is read: a fuzz run leaves /tmp as it found it.
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
  return 0;
}
