# io/ is the only layer that includes assimp; it also owns file formats
# (scene TOML, trajectories, PNG frames).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(assimp REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json REQUIRED)
file(GLOB io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(papilio_io STATIC ${io_sources} ${CMAKE_CURRENT_SOURCE_DIR}/scene_file.h)
set_target_properties(papilio_io PROPERTIES LINKER_LANGUAGE CXX)
target_link_libraries(papilio_io
  PUBLIC papilio_scene papilio_anim papilio_physics nlohmann_json::nlohmann_json papilio_options
  PRIVATE assimp::assimp tomlplusplus::tomlplusplus PkgConfig::LIBDEFLATE Threads::Threads)
