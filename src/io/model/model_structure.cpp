#include "io/model/model_structure.h"

#include "io/file/file_names.h"
#include "io/model/collada_structure.h"
#include "io/model/external_files.h"
#include "io/model/fbx_structure.h"
#include "io/model/gltf_json.h"
#include "io/model/gltf_structure.h"
#include "io/model/mapped_file.h"
#include "io/model/obj_structure.h"
#include "io/model/ply_structure.h"

namespace papilio::io::detail {

void check_model_structure(const std::filesystem::path& path, const std::string& what) {
  const std::string extension = lowercase_extension(path);
  if (extension == ".stl") return;
  const std::string source = what + " " + path.string();
  const MappedFile file(path, what);
  const std::filesystem::path folder = path.parent_path();
  if (extension == ".glb" || extension == ".gltf")
    check_external_files(
        folder,
        check_gltf_structure(gltf_json_of(file.bytes(), extension == ".glb", source), source),
        source);
  else if (extension == ".obj")
    check_external_files(folder, obj_external_files(file.bytes(), path, source), source);
  else if (extension == ".dae")
    check_collada_structure(file.bytes(), source);
  else if (extension == ".fbx")
    check_fbx_structure(file.bytes(), source);
  else if (extension == ".ply")
    check_ply_structure(file.bytes(), source);
}

}  // namespace papilio::io::detail
