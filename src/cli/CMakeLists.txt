find_package(CLI11 REQUIRED)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(papilio_cli_lib STATIC ${cli_sources})
target_link_libraries(papilio_cli_lib PUBLIC papilio_render papilio_io_scene papilio_io_frames papilio_io_video papilio_io_exr papilio_io_model
  papilio_io_export papilio_io_controls papilio_io_guide papilio_io_wind papilio_io_plot papilio_plan papilio_io_file papilio_scene papilio_anim
  papilio_physics CLI11::CLI11 papilio_options)
target_compile_definitions(papilio_cli_lib PRIVATE
  PAPILIO_VERSION="${PROJECT_VERSION}"
  PAPILIO_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/assets/butterfly.glb"
  # export --format fbx runs the Blender conversion script that ships in src/tools/blender/.
  PAPILIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(papilio main.cpp)
target_link_libraries(papilio PRIVATE papilio_cli_lib papilio_options)
# The binary sits at the top of the build folder so README commands stay short.
set_target_properties(papilio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
