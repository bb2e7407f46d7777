# Scene configuration: the embedded default, TOML files, --set and flag overrides.
find_package(tomlplusplus REQUIRED)
add_library(papilio_io_scene STATIC scene_file.cpp scene_keys.cpp scene_key_reference.cpp scene_path.cpp
  scene_instances.cpp default_scene.cpp)
target_link_libraries(papilio_io_scene PUBLIC papilio_scene papilio_physics papilio_plan papilio_io_file papilio_base papilio_options
  PRIVATE tomlplusplus::tomlplusplus)
