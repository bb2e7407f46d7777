# Guides for the planner: a CSV curve, or a node's animated translation read through assimp.
find_package(assimp REQUIRED)
add_library(papilio_io_guide STATIC guide_file.cpp)
target_link_libraries(papilio_io_guide PUBLIC papilio_plan papilio_base
  PRIVATE papilio_io_file papilio_io_model assimp::assimp)
