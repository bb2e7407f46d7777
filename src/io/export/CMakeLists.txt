# Exports: glTF through assimp (one document editor for what assimp misses),
# FBX through Blender, Nuke .chan, trajectories. (The camera read back is an
# import: io/model/camera_import.h.)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(papilio_io_export STATIC
  gltf_writer.cpp gltf_scene_builder.cpp gltf_document.cpp animation_export.cpp
  chan_writer.cpp fbx_export.cpp trajectory_file.cpp)
target_link_libraries(papilio_io_export
  PUBLIC papilio_io_file papilio_scene papilio_anim papilio_physics nlohmann_json::nlohmann_json
         papilio_options
  PRIVATE papilio_io_image papilio_io_model assimp::assimp)
