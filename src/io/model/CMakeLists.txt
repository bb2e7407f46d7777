# Model import through assimp, node binding, library versions; the camera read
# back from a glTF; the structure checks that bound what reaches assimp.
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
add_library(papilio_io_model STATIC model_import.cpp model_binding.cpp assimp_version.cpp
  node_animation.cpp camera_import.cpp scene_import.cpp abandonable_call.cpp model_formats.cpp
  model_file_check.cpp model_structure.cpp mapped_file.cpp node_graph.cpp gltf_json.cpp
  gltf_structure.cpp collada_structure.cpp xml_tags.cpp fbx_records.cpp fbx_structure.cpp
  ply_structure.cpp external_files.cpp obj_structure.cpp)
target_link_libraries(papilio_io_model PUBLIC papilio_scene papilio_base papilio_options
  PRIVATE papilio_io_image papilio_io_file assimp::assimp nlohmann_json::nlohmann_json
          Threads::Threads)
