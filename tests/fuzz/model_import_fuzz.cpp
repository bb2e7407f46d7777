// A model file in each format the readers take (io/model/model_formats.h), as
// `[model] file` loads it, the node binding that follows, and a glTF read as
// `[camera] file`. A first byte below the number of formats picks the
// extension the rest is written under (kModelExtensions[byte]); any other
// input is a .glb as it stands, so the corpus's GLB findings stay valid.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "base/input_error.h"
#include "fuzz_target.h"
#include "io/model/camera_import.h"
#include "io/model/model_binding.h"
#include "io/model/model_formats.h"
#include "io/model/model_import.h"

// assimp 5.2 leaks what it built when an importer gives up half way (the STL
// importer's meshes and nodes on a malformed facet, found here): its bug,
// not a finding. Only allocations made inside libassimp are excused.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so"; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& formats = papilio::io::kModelExtensions;
  std::string_view extension = ".glb";
  if (size > 0 && data[0] < formats.size()) {
    extension = formats[data[0]];
    ++data;
    --size;
  }
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() /
      ("papilio_fuzz_model_" + std::to_string(::getpid()) + std::string(extension));
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const papilio::scene::Model model = papilio::io::load_model(file);
    papilio::io::bind_model_nodes(model, "body", "wing_left", "wing_right", file.string());
  } catch (const papilio::InputError&) {
  }
  if (extension == ".glb" || extension == ".gltf") {
    try {
      papilio::io::read_camera_file(file, "Camera");
    } catch (const papilio::InputError&) {
    }
  }
  // Each input's file goes when it is read: a fuzz run leaves /tmp as it found it.
  std::error_code ignored;
  std::filesystem::remove(file, ignored);
  return 0;
}
