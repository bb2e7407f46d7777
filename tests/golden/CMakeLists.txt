# Golden-image, analytic image and determinism tests (DESIGN.md "Golden-image
# tests"). They need a live GL context: named *GLTest, labelled gl.
# Regenerate the goldens on purpose with PAPILIO_UPDATE_GOLDENS=1 (see
# golden_gltest.cpp and GOLDEN_INFO.txt).
papilio_add_test_folder(papilio_golden
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/golden_image.cpp
  LIBS papilio_cli_lib papilio_butterfly_asset papilio_io_image papilio_io_model papilio_render
       papilio_scene papilio_anim)
# The split-render test runs the real binary.
add_dependencies(papilio_golden_gltests papilio)
