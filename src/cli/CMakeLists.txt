# The command line: options parsed into a struct, then one library call.
find_package(CLI11 REQUIRED)
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(papilio_cli_lib STATIC ${cli_sources})
target_link_libraries(papilio_cli_lib PUBLIC papilio_clip papilio_io_plot CLI11::CLI11 papilio_options)
# CLI11 is header-only and every command includes it: parsed once, not once a command.
target_precompile_headers(papilio_cli_lib PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp>)
target_compile_definitions(papilio_cli_lib PRIVATE
  PAPILIO_VERSION="${PROJECT_VERSION}"
  # export --format fbx runs the Blender conversion script that ships in src/tools/blender/.
  PAPILIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(papilio main.cpp)
target_link_libraries(papilio PRIVATE papilio_cli_lib papilio_options)
# The binary sits at the top of the build folder so README commands stay short.
set_target_properties(papilio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
