# render/ is the only layer that includes GL. Every GL entry point is loaded
# through the current context's own GetProcAddress (OSMesa or EGL) with a glad
# loader generated at build time: linking libOpenGL/libGL for GL calls makes the
# OSMesa path render black when libOpenGL comes first in the link order.
find_package(glm REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_program(GLAD_EXECUTABLE glad REQUIRED DOC "glad 2 generator (python3-glad)")

# --- glad: GL 3.3 core, no extensions, no built-in libGL loader ---------------
set(glad_dir ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --extensions= --out-path ${glad_dir}
          --reproducible --quiet c
  COMMENT "Generating glad GL 3.3 core loader (offline, --reproducible)"
  VERBATIM)
add_library(papilio_glad STATIC ${glad_dir}/src/gl.c ${glad_dir}/include/glad/gl.h)
# Generated third-party code: built without papilio's -Werror.
target_include_directories(papilio_glad SYSTEM PUBLIC ${glad_dir}/include)
set_target_properties(papilio_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- shaders embedded as string literals --------------------------------------
file(GLOB shader_files CONFIGURE_DEPENDS
  ${PAPILIO_SOURCE_DIR}/shaders/*.glsl
  ${PAPILIO_SOURCE_DIR}/shaders/*.vert
  ${PAPILIO_SOURCE_DIR}/shaders/*.geom
  ${PAPILIO_SOURCE_DIR}/shaders/*.frag)
list(SORT shader_files)
string(REPLACE ";" "|" shader_arg "${shader_files}")
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_cpp} -DSHADERS=${shader_arg}
          -P ${PAPILIO_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${shader_files} ${PAPILIO_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders/ into the binary"
  VERBATIM)

# render/ is grouped by what each file serves: gl/ (context, loader, objects,
# programs), model/ (what is uploaded and instanced), frame/ (per-frame
# values, targets, readback), passes/ (one file per pass), renderer.* on top.
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/model/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/frame/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/passes/*.cpp)
add_library(papilio_render STATIC ${render_sources} ${embedded_cpp})
target_link_libraries(papilio_render
  PUBLIC papilio_scene glm::glm papilio_options
  PRIVATE papilio_glad PkgConfig::OSMESA PkgConfig::EGL)
