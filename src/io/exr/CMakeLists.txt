# EXR output: multi-layer OpenEXR 3 files (Debian: libopenexr-dev).
pkg_check_modules(OPENEXR REQUIRED IMPORTED_TARGET GLOBAL OpenEXR)
find_package(glm REQUIRED)
add_library(papilio_io_exr STATIC exr_encoder.cpp cryptomatte.cpp)
target_link_libraries(papilio_io_exr PUBLIC papilio_base papilio_options glm::glm
  PRIVATE PkgConfig::OPENEXR)
