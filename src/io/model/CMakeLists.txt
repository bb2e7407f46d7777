# Model import through assimp, node binding, library versions.
find_package(assimp REQUIRED)
add_library(papilio_io_model STATIC model_import.cpp model_binding.cpp library_versions.cpp
  node_animation.cpp)
target_link_libraries(papilio_io_model PUBLIC papilio_scene papilio_base papilio_options
  PRIVATE papilio_io_image papilio_io_file assimp::assimp)
