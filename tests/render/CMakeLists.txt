# Tests that need a live GL context are named *GLTest (Magnum's convention) and
# labelled gl, so `ctest -L gl` runs them and headless CI can choose to.
file(GLOB render_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_gltest.cpp)
if(render_tests)
  papilio_add_test(papilio_render_gltests SOURCES ${render_tests} LIBS papilio_render LABELS gl)
endif()
